// The episode's end of the Webots controller channel: the shared region (a memfd holding an
// abwb_region and the devices' bulk data) and the lockstep with the controller process. The
// layout and the protocol are webots/channel/abwb_channel.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "webots/channel/abwb_channel.h"

namespace ab::webots {

class ChannelRegion {
 public:
  // A region with room for `bulk_bytes` of device data after the abwb_region; zeroed, magic and
  // version set. Throws std::runtime_error when the kernel refuses.
  explicit ChannelRegion(std::size_t bulk_bytes);
  ~ChannelRegion();
  ChannelRegion(const ChannelRegion&) = delete;
  ChannelRegion& operator=(const ChannelRegion&) = delete;

  abwb_region& header() { return *header_; }
  const abwb_region& header() const { return *header_; }
  // The byte at `offset` from the region's start (offsets as abwb_device.data_offset gives).
  std::uint8_t* at(std::uint64_t offset) { return base_ + offset; }
  // Where the bulk data begins (the first free offset for a device's data).
  static std::uint64_t bulkStart();
  int fd() const { return fd_; }

  // The controller's request, once it has posted one: the episode's side owns the region from
  // then on. Waits at most `slice_s` of wall time; false when nothing came.
  bool waitForRequest(double slice_s);
  // Hands the region back to the controller (its step returns).
  void release();

 private:
  int fd_ = -1;
  std::size_t bytes_ = 0;
  std::uint8_t* base_ = nullptr;
  abwb_region* header_ = nullptr;
  std::uint32_t seen_client_seq_ = 0;
  int spin_iterations_ = 200;  // pauses before sleeping on the futex (none on one core)
};

}  // namespace ab::webots
