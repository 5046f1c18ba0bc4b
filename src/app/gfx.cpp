// The loader of animat_gfx.so (app/gfx.hpp).
#include "app/gfx.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace animat::app::gfx {

namespace {

const Module& load() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string path = ((ec ? std::filesystem::path(".") : exe.parent_path()) / "animat_gfx.so").string();
  // RTLD_NOW: a symbol the executable lacks fails here, in one line, not at its first call.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw std::runtime_error("cannot load the render module: " + (why ? std::string(why) : path + ": unknown reason"));
  }
  const void* table = ::dlsym(handle, "animat_gfx_module");
  if (!table) throw std::runtime_error(path + ": not the render module (no animat_gfx_module in it)");
  return *static_cast<const Module*>(table);  // never unloaded: its code runs until exit
}

}  // namespace

const Module& module() {
  static const Module& m = load();
  return m;
}

}  // namespace animat::app::gfx
