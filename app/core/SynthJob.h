#pragma once
// `plumb synth` as a function: a generated building written as DIR/model.glb + DIR/truth.json.

#include <QString>

#include "desktop/synth/BuildingSynth.h"

namespace plumb {

struct SynthOutcome {
  QString modelPath;
  QString truthPath;
  std::size_t rooms = 0;
  std::size_t elements = 0;
  std::size_t triangles = 0;
};

/// Creates `folder` when needed. Throws Error.
SynthOutcome runSynth(const SynthOptions& options, const QString& folder);

/// "apartment" or "lab"; throws Error(InvalidArgument) otherwise.
SynthKind parseSynthKind(const QString& text);

}  // namespace plumb
