// The GPDM model file (format "chirotrack-gpdm", version 1), documented in docs/gpdm.md.
//
// JSON holding the reference code's variables under their names and meanings:
// X (N x q), Y (N x D, centred), mean (D), w (D), theta [th1, th2, th3],
// thetad [thd1, thd2, thd3, thd4], segments (1-based first frames, as the
// reference code's `segments`), dynamics ("first" | "second"),
// difference_outputs, balance (lambda), kappa, and the pose column names.
// Matrices are row-major lists of rows.
#pragma once

#include <string>

#include "core/gpdm/model.h"
#include "core/util/expected.h"

namespace chiro::gpdm {

std::string FormatModelJson(const Model& model);
util::Expected<Model> ParseModelJson(const std::string& text, const std::string& source);
util::Expected<Model> ReadModelFile(const std::string& path);

}  // namespace chiro::gpdm
