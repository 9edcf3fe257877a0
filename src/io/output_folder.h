#pragma once
// Output folders belong to their owner: pdamp writes into a folder that is new, empty, or marked
// as an earlier pdamp run's by the marker file it writes there first, and never replaces or
// removes a file it did not write (docs/reliability.md, Output folders).
#include <string>
#include <vector>

namespace pdamp {

/// The marker file: its presence says the folder's files under pdamp's output names are pdamp's.
inline constexpr const char* kOutputMarker = "pdamp.outputs";

/// The names pdamp writes in a folder: a run's folder, or a batch's (its own files and a run's
/// folder per row).
struct FolderLayout {
  std::vector<std::string> files;                                    ///< regular expressions of file names
  std::vector<std::pair<std::string, const FolderLayout*>> folders;  ///< folder name expression, its layout
};

/// What a run (`pdamp run`, and `pdamp render`, `frf`, `ringdown` after it) writes in its folder.
const FolderLayout& run_folder_layout();

/// A batch's folder: batch.log, summary.csv and a run's folder for each of `row_folders`.
FolderLayout batch_folder_layout(const std::vector<std::string>& row_folders);

/// Readies `dir` for outputs laid out as `layout`: creates it, or accepts it when it is empty or
/// marked and holds nothing but pdamp's outputs; then writes the marker (before any output). A
/// file in the way, or a folder holding files pdamp did not write, throws InputError naming them;
/// `force` accepts such files beside the outputs, but never one under an output's name.
void claim_output_folder(const std::string& dir, const FolderLayout& layout, bool force);

}  // namespace pdamp
