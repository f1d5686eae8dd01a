#pragma once
// Files the program runs beside itself. An installed ritstar (cmake --install: PREFIX/bin/ritstar)
// finds them under PREFIX/share/ritstar, located from the program's own path (/proc/self/exe), so
// that it works wherever it is installed and whether or not the source tree is still there; the
// program in the build tree (build/ritstar), which has no share directory beside it, uses the
// source tree it was built from.
#include <filesystem>
#include <string>

namespace ritstar {

// The running program's path (/proc/self/exe), or empty where it cannot be read.
std::filesystem::path program_path();

// experiments/plots/plot_results.py for the program at `program`: PREFIX/share/ritstar/plots/
// plot_results.py when the program is PREFIX/bin/ritstar and that file exists, else the source
// tree's.
std::filesystem::path plot_script_for(const std::filesystem::path& program, const std::filesystem::path& source_dir);

// The same for the running program and the source tree it was built from.
std::filesystem::path plot_script();

}  // namespace ritstar
