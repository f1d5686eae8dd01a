#pragma once
// The one way experiments/ reads a whole file: scene and config files, campaign.yaml, metadata.yaml
// and the result files.
#include <string>

namespace ritstar {

// The file's bytes; throws InputError(path, "cannot open file") when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace ritstar
