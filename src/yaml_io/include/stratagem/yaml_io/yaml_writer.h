#pragma once
/// @file Writing the YAML files people read (strategies, scenes, demonstrations) with yaml-cpp's
/// emitter: numbers in their shortest exact form, poses and number lists in flow style, so that
/// what yaml_reader.h reads back is the very value written.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "stratagem/core/interval_union.h"
#include "stratagem/core/pose.h"

namespace stratagem::yaml_io {

/// The shortest text that reads back as exactly `value` ("0.1", "5", "1e-07"), or ".inf" /
/// "-.inf" for the infinities. Pre-condition: `value` is not NaN (throws UsageError).
std::string numberText(double value);

/// Writes a number as numberText gives it (a plain scalar, so it reads back as a number).
void emitNumber(YAML::Emitter& out, double value);

/// Writes a flow list of numbers, e.g. `[0, 0.5, .inf]`.
void emitNumbers(YAML::Emitter& out, const std::vector<double>& values);

/// Writes `[lo, hi]` in flow style.
void emitPair(YAML::Emitter& out, const Interval<double>& interval);

/// Writes a pose as `{xyz: [...], rpy_deg: [...]}` in flow style, leaving out a zero part
/// (the identity is `{}`), as readPose reads it.
void emitPose(YAML::Emitter& out, const Pose& pose);

/// How a file refers to `path` when it is saved in `folder`: the path relative to `folder` (both
/// taken from the working directory when relative), or `path` as it is when `folder` is empty.
/// readPath in a file saved in `folder` resolves the text to the same file again.
std::string pathText(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace stratagem::yaml_io
