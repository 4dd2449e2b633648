// Plugin loading with dlopen; see plugins.hpp.
#include "batch/plugins/plugins.hpp"

#include <dlfcn.h>
#include <openssl/evp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "robot/api/input_error.hpp"
#include "robot/api/plugin_api.hpp"

namespace ab {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw InputError(path, 0, "plugin", message);
}

template <class Fn>
Fn symbol(void* handle, const char* name) {
  return reinterpret_cast<Fn>(dlsym(handle, name));
}

}  // namespace

std::string fileSha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot read the file");
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  if (!ctx || EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr) != 1) {
    EVP_MD_CTX_free(ctx);
    throw std::runtime_error("OpenSSL could not start a SHA-256 digest");
  }
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    EVP_DigestUpdate(ctx, buffer, static_cast<std::size_t>(in.gcount()));
  }
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  EVP_DigestFinal_ex(ctx, digest, &size);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  for (unsigned int i = 0; i < size; ++i) {
    char byte[3];
    std::snprintf(byte, sizeof byte, "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

LoadedPlugin loadPlugin(const std::string& path, Components& components) {
  if (!std::filesystem::is_regular_file(path)) fail(path, "no such file");
  LoadedPlugin out;
  out.path = path;
  out.sha256 = fileSha256(path);
  // A path without a slash would make dlopen search the library path instead of this file.
  const std::string open_path = path.find('/') == std::string::npos ? "./" + path : path;
  void* handle = dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) fail(path, std::string("not a loadable shared library: ") + dlerror());
  const auto abi = symbol<int (*)()>(handle, "aislebench_plugin_abi");
  const auto version = symbol<const char* (*)()>(handle, "aislebench_plugin_version");
  const auto registration = symbol<PluginRegisterFn>(handle, "aislebench_plugin_register");
  if (!abi || !version || !registration)
    fail(path, "not an aislebench plugin (no AISLEBENCH_PLUGIN entry point)");
  if (abi() != AISLEBENCH_PLUGIN_ABI)
    fail(path, "built for plugin ABI " + std::to_string(abi()) + ", this aislebench speaks ABI " +
                   std::to_string(AISLEBENCH_PLUGIN_ABI) + ": rebuild it against this version");
  out.version = version() ? version() : "";
  std::vector<std::size_t> before;
  forEachTable(components, [&](const TableKeys&, const auto& table) {
    before.push_back(table.entries().size());
  });
  PluginRegistrar registrar(components, path);
  try {
    registration(registrar);
  } catch (const std::exception& e) {
    fail(path, std::string("registration failed: ") + e.what());
  }
  std::size_t t = 0;
  forEachTable(components, [&](const TableKeys& keys, const auto& table) {
    const auto& added = table.entries();
    for (std::size_t i = before[t]; i < added.size(); ++i)
      out.components.push_back(std::string(keys.kind) + " " + added[i].name);
    ++t;
  });
  return out;
}

}  // namespace ab
