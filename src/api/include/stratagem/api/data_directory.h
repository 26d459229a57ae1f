#pragma once
/// @file Where the shipped data (robots, scenes, strategies, the segmenter model) is, found
/// relative to the program or module that runs, so that a moved or installed binary keeps it.

#include <filesystem>

namespace stratagem::api {

/// The shipped data folder: $STRATAGEM_DATA when set, else the first `share/stratagem/data`
/// found in the folder of the binary holding this library (the program, or the Python module)
/// or one of its parents (an install puts it at PREFIX/share/stratagem/data; the build tree
/// links BUILD/share/stratagem/data to the sources' data). InputError when there is none.
std::filesystem::path dataDirectory();

/// The viewer's script bundle: share/stratagem/viewer/viewer.js, found as the data folder is
/// (beside the program or module, or above it). InputError when there is none.
std::filesystem::path viewerScript();

/// The shipped keyframe segmenter: dataDirectory() / "models/segmenter.json".
std::filesystem::path defaultSegmenter();

}  // namespace stratagem::api
