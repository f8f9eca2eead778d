// Where jl2p's shipped files (models/, config/, launch/) are, for defaults the user did not
// name. The first of:
//   1. $JL2P_DATA_DIR, when set (a folder; set to anything else, nothing is found and shipped
//      files are looked for under it, so errors name it);
//   2. PREFIX/share/jl2p beside an installed program PREFIX/bin/jl2p (or PREFIX/lib/jl2p/...):
//      the program's own folder decides, so an installed or moved prefix keeps working;
//   3. the source tree the program was built from, but only while the program runs from that
//      build's own folder (a copied binary does not read through a path compiled into it).
// Nothing found: no data folder, and a shipped file's path is where an installation would
// hold it, so that the error ("...: no such file") names the place looked in.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace jl2p {

struct DataDir {
  std::filesystem::path path;
  std::string origin;  // "JL2P_DATA_DIR", "installed", "source tree; the program runs from ..."
};

std::optional<DataDir> find_data_dir();
// `relative` (e.g. "models/sequence_procedural.jl2pmodel") in the data folder (see above).
std::filesystem::path shipped_file(const std::filesystem::path& relative);
// One line for `jl2p version`: where the shipped files come from, or where they were looked for.
std::string describe_data_dir();

}  // namespace jl2p
