#pragma once
// The data an installed heed ships in share/heed: the assemblies (as files to read and copy;
// they are built in as well) and the user-study transcripts (docs/design.md, "Install").
#include <optional>
#include <string>
#include <string_view>

namespace heed {

/// share/heed beside the running binary (BINDIR/../share/heed for the configured install
/// directories), when that directory exists: an installed heed under any prefix or DESTDIR
/// finds its data, and one run from its build tree has none.
std::optional<std::string> installed_data_dir();

/// The file SUBDIR/NAME, or SUBDIR/NAME + `ext`, in installed_data_dir(), when `name` is a
/// plain file name (no '/', not starting with '.') and that file exists; nullopt otherwise.
std::optional<std::string> installed_data_file(std::string_view subdir, std::string_view name, std::string_view ext);

}  // namespace heed
