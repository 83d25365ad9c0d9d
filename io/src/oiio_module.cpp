// oiio_codec(): finds and loads libomni3d_oiio.so (oiio_codec.h).
#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "oiio_codec.h"

namespace omni3d::oiio {
namespace {

namespace fs = std::filesystem;

constexpr const char* kModule = "libomni3d_oiio.so";

// Where the module is looked for, in order: the dynamic loader's own search (the executable's
// RUNPATH: the build tree's lib/ and, installed, $ORIGIN/../lib; LD_LIBRARY_PATH), beside the
// executable's ../lib, and the install prefix's library folder (a program of another project
// that links omni3d's installed libraries).
std::vector<std::string> candidates() {
  std::vector<std::string> out{kModule};
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) out.push_back((exe.parent_path().parent_path() / "lib" / kModule).string());
  out.push_back((fs::path(OMNI3D_INSTALL_LIBDIR) / kModule).string());
  return out;
}

const Codec* load() {
  std::string tried;
  for (const std::string& path : candidates()) {
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (module == nullptr) {
      tried += "\n  " + path + ": " + dlerror();
      continue;
    }
    using EntryPoint = const Codec* (*)();
    auto entry = reinterpret_cast<EntryPoint>(dlsym(module, kEntryPoint));
    const Codec* codec = entry != nullptr ? entry() : nullptr;
    if (codec != nullptr && codec->abi == kAbi) return codec;  // kept loaded: the process's
    tried += "\n  " + path + ": not this build's module (no " + kEntryPoint + " of ABI " +
             std::to_string(kAbi) + ")";
    dlclose(module);
  }
  throw std::runtime_error(std::string("omni3d's OpenImageIO module ") + kModule +
                           " (image files other than plain PNGs, and every image written) " +
                           "cannot be loaded; omni3d is not installed whole. Tried:" + tried);
}

}  // namespace

const Codec& oiio_codec() {
  static const Codec* const codec = load();
  return *codec;
}

}  // namespace omni3d::oiio
