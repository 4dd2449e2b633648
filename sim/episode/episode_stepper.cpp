// Stepping one episode from outside; see episode_stepper.hpp. The agent program and the caller
// take turns through one mutex: exactly one of them runs at any time, so the episode is as
// deterministic as a batch's.
#include "sim/episode/episode_stepper.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/episode/episode.hpp"
#include "sim/episode/episode_world.hpp"

namespace ab {

struct EpisodeStepper::Channel {
  enum class Turn { Caller, Agent };
  std::mutex mutex;
  std::condition_variable changed;
  Turn turn = Turn::Caller;
  bool have_observation = false;  // the agent waits with a fresh observation
  bool episode_over = false;
  bool cancelled = false;  // the caller left: the agent ends the episode
  AgentObservation observation;
  WheelCommand action;
  // The world's counters before the agent's step, set by the episode's observer (the agent
  // program sees only its sensor port).
  int blocks_in_basket = 0;
  int collisions = 0;
  std::optional<EpisodeRow> row;
};

namespace {

// Thrown on the episode's thread when the caller leaves mid-episode.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("the stepped episode was ended by its caller") {}
};

// Hands the observation to the caller and waits for its wheel command (the episode's thread).
WheelCommand exchange(EpisodeStepper::Channel& channel, AgentObservation o);

// The agent as the built-in stack's controller.
class AgentController final : public Controller {
 public:
  explicit AgentController(std::shared_ptr<EpisodeStepper::Channel> channel)
      : channel_(std::move(channel)) {}
  WheelCommand step(const ControlInput& in) override {
    AgentObservation o;
    o.control = in;
    o.new_segment = new_segment_;
    new_segment_ = false;
    return exchange(*channel_, std::move(o));
  }
  void beginSegment() override { new_segment_ = true; }

 private:
  std::shared_ptr<EpisodeStepper::Channel> channel_;
  bool new_segment_ = false;
};

class AgentProgram final : public RobotProgram {
 public:
  AgentProgram(std::shared_ptr<EpisodeStepper::Channel> channel, const RobotKnowledge& k)
      : channel_(std::move(channel)),
        start_(k.start),
        radius_m_(k.robot.odometry.wheel_radius_m),
        track_m_(k.robot.odometry.track_m),
        step_s_(k.control_step_s) {}

  void begin(SensorPort& sensors, const RunStart&) override {
    sensors.enable(Sensor::Encoders, step_s_);
    sensors.enable(Sensor::Compass, step_s_);
    sensors.enable(Sensor::Lidar, step_s_);
    first_ = true;
    odometry_ = {};
  }

  void step(SensorPort& sensors, CommandSink& commands) override {
    AgentObservation o;
    o.t_s = sensors.time_s();
    o.encoders = sensors.encoders();
    o.compass = sensors.compass();
    if (const LidarScan* scan = sensors.lidar()) last_ranges_ = scan->ranges_m;
    o.lidar_ranges_m = last_ranges_;
    integrate(o.encoders);
    o.odometry = odometry_;
    // The truth counters, from the episode's observer of the world.
    o.blocks_in_basket = channel_->blocks_in_basket;
    o.collisions = channel_->collisions;
    commands.setWheels(exchange(*channel_, std::move(o)));
  }

  bool finished() const override { return false; }  // the time limit ends the episode
  void report(StepReport& out) const override {
    out.odometry_pose = odometry_;
    out.world_pose = start_.compose(odometry_);
  }

 private:
  // Differential-drive dead reckoning with the believed wheel radius and track.
  void integrate(const EncoderReading& e) {
    if (!first_) {
      const double dl = (e.left_rad - last_.left_rad) * radius_m_;
      const double dr = (e.right_rad - last_.right_rad) * radius_m_;
      const double d = 0.5 * (dl + dr), dyaw = (dr - dl) / track_m_;
      const double mid = odometry_.yaw_rad + 0.5 * dyaw;
      odometry_ = {odometry_.x_m + d * std::cos(mid), odometry_.y_m + d * std::sin(mid),
                   wrapAngle(odometry_.yaw_rad + dyaw)};
    }
    first_ = false;
    last_ = e;
  }

  std::shared_ptr<EpisodeStepper::Channel> channel_;
  Pose2 start_;
  double radius_m_, track_m_, step_s_;
  bool first_ = true;
  EncoderReading last_;
  Pose2 odometry_;
  std::vector<double> last_ranges_;
};

WheelCommand exchange(EpisodeStepper::Channel& channel, AgentObservation o) {
  std::unique_lock lock(channel.mutex);
  channel.observation = std::move(o);
  channel.have_observation = true;
  channel.turn = EpisodeStepper::Channel::Turn::Caller;
  channel.changed.notify_all();
  channel.changed.wait(lock, [&] {
    return channel.cancelled || channel.turn == EpisodeStepper::Channel::Turn::Agent;
  });
  if (channel.cancelled) throw Cancelled();
  return channel.action;
}

}  // namespace

EpisodeStepper::EpisodeStepper(Components& components) : channel_(std::make_shared<Channel>()) {
  std::weak_ptr<Channel> channel = channel_;
  components.programs.add(
      {kAgentProgram,
       "the agent of aislebench.Env: wheel commands from outside, one per control step",
       {},
       [channel](const ProgramContext& k) -> std::unique_ptr<RobotProgram> {
         std::shared_ptr<Channel> c = channel.lock();
         if (!c) throw std::logic_error("the stepper of this agent is gone");
         return std::make_unique<AgentProgram>(c, k.knowledge);
       },
       "aislebench.Env"});
  components.controllers.add(
      {kAgentProgram,
       "the agent of aislebench.Env as the stack's controller: wheel commands from outside",
       {},
       [channel](const ControllerContext&) -> std::unique_ptr<Controller> {
         std::shared_ptr<Channel> c = channel.lock();
         if (!c) throw std::logic_error("the stepper of this agent is gone");
         return std::make_unique<AgentController>(c);
       },
       "aislebench.Env"});
}

EpisodeStepper::~EpisodeStepper() { finish(); }

void EpisodeStepper::finish() {
  if (!episode_.joinable()) return;
  {
    std::lock_guard lock(channel_->mutex);
    channel_->cancelled = true;
    channel_->changed.notify_all();
  }
  episode_.join();
}

bool EpisodeStepper::reset(const ScenarioSet& set, int config, int episode) {
  if (config < 0 || config >= static_cast<int>(set.configs.size()))
    throw std::out_of_range("no configuration " + std::to_string(config));
  if (set.configs[config].program.name != kAgentProgram &&
      set.configs[config].control.controller != kAgentProgram)
    throw std::invalid_argument(std::string("the scenario's program.name or control.controller "
                                            "must be ") +
                                kAgentProgram);
  finish();
  {
    std::lock_guard lock(channel_->mutex);
    channel_->turn = Channel::Turn::Agent;
    channel_->have_observation = channel_->episode_over = channel_->cancelled = false;
    channel_->row.reset();
  }
  row_.reset();
  std::shared_ptr<Channel> c = channel_;
  // The episode's thread owns a copy of its scenario: the caller's set may be gone before a
  // cancelled episode has unwound (found by ASan: a reset, then the set destroyed first).
  episode_ = std::thread([c, scenario = set.configs[config], config, episode] {
    // Only the episode's thread touches the counters (the caller waits its turn).
    EpisodeOutput out = runObservedEpisode(scenario, config, episode, [c](EpisodeWorld& world) {
      c->blocks_in_basket = world.armTruth().blocksInBasket();
      c->collisions = world.base().collisions();
    });
    std::lock_guard lock(c->mutex);
    c->row = std::move(out.row);
    c->episode_over = true;
    c->turn = Channel::Turn::Caller;
    c->changed.notify_all();
  });
  return waitForEpisode();
}

bool EpisodeStepper::step(const WheelCommand& wheels) {
  {
    std::lock_guard lock(channel_->mutex);
    if (channel_->episode_over || !episode_.joinable())
      throw std::logic_error("step() after the episode ended: call reset()");
    channel_->action = wheels;
    channel_->have_observation = false;
    channel_->turn = Channel::Turn::Agent;
    channel_->changed.notify_all();
  }
  return waitForEpisode();
}

bool EpisodeStepper::waitForEpisode() {
  std::unique_lock lock(channel_->mutex);
  channel_->changed.wait(lock, [&] { return channel_->turn == Channel::Turn::Caller; });
  if (channel_->episode_over) {
    row_ = channel_->row;
    lock.unlock();
    episode_.join();
    return false;
  }
  observation_ = channel_->observation;
  return true;
}

}  // namespace ab
