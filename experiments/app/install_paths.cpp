#include "experiments/app/install_paths.hpp"

#include <system_error>

// RITSTAR_SOURCE_DIR: the source tree, defined for ritstar_app by experiments/app/CMakeLists.txt.

namespace ritstar {
namespace fs = std::filesystem;

fs::path program_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self;
}

fs::path plot_script_for(const fs::path& program, const fs::path& source_dir) {
  // PREFIX/bin/ritstar -> PREFIX/share/ritstar/plots (experiments/app/CMakeLists.txt installs it).
  if (!program.empty()) {
    const fs::path installed = program.parent_path().parent_path() / "share" / "ritstar" / "plots" / "plot_results.py";
    std::error_code ec;
    if (fs::is_regular_file(installed, ec)) return installed;
  }
  return source_dir / "experiments" / "plots" / "plot_results.py";
}

fs::path plot_script() {
  return plot_script_for(program_path(), RITSTAR_SOURCE_DIR);
}

}  // namespace ritstar
