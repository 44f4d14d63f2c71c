#pragma once
// vfd's own plugin libraries (CMake MODULE targets: the `vfd` subcommands and
// the OpenImageIO image plugin), loaded when first needed so that a program
// pays for a heavy dependency only when it uses it.
#include <filesystem>
#include <string>
#include <vector>

namespace vfd {

/// The folders searched for module files, in order: $VFD_MODULE_DIR (when
/// set); `../modules` from the folder of the running program (build/app/vfd
/// and build/tests/* find build/modules); the build's module folder, compiled
/// in.
std::vector<std::filesystem::path> moduleSearchPath();

/// The address of `symbol` in the module file `file` (e.g.
/// "libvfd_cmd_paint.so"), loading the module on first use; it stays loaded.
/// Thread-safe. Throws vfd::Error naming the file, the folders searched and
/// the loader's message when the module or the symbol cannot be found.
void* moduleSymbol(const std::string& file, const std::string& symbol);

}  // namespace vfd
