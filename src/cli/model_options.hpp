#pragma once
// The options of reading a model file that `model`, `classify` and `generate` share:
// --segment and --feature-angle (docs/models.md, "Surfaces"), --circle-sectors (docs/models.md,
// "Circles"). Their defaults are ModelOptions' own.
#include <CLI/CLI.hpp>

#include "model/read_model.hpp"

namespace funsheet::cli {

/// Adds --segment auto|polygons|feature-angle, --feature-angle DEG and --circle-sectors 4|8 to
/// `app`, parsed into `o` (which must outlive the parse, e.g. held by the command's shared
/// arguments). With `auto_sectors` (generate's): --circle-sectors 4|8|auto, auto the default,
/// *auto_sectors set when it is chosen (generate::generate_file).
void add_model_options(CLI::App& app, ModelOptions& o, bool* auto_sectors = nullptr);

}  // namespace funsheet::cli
