#pragma once

#include <exception>
#include <memory>

#include <QString>

#include "engine/intent/intention_model.h"

namespace intentscope::widgets {

/// Where the desktop tool keeps the intention models it trains:
/// <AppDataLocation>/models, i.e. ~/.local/share/Intentscope/intentscope/models.
QString defaultModelDirectory();

/// The cached model of the simulated demo study in `directory`. The name
/// carries the simulator and model-file versions, so a regenerated demo study
/// or a new model format is trained afresh rather than paired with a stale model.
QString demoModelFile(const QString& directory);

/// The file "Model → Train on This Study" writes for the study in `studyDir`
/// named `studyName`: <directory>/<name>-<8 hex digits of the directory's hash>.json,
/// so studies with the same name in different places keep their own model.
QString trainedModelFile(const QString& directory, const QString& studyDir, const QString& studyName);

/// Reads a model file (intent::LoadIntentionModel, any file `intentscope-cli
/// train` wrote). Throws what it throws: intentscope::InputError naming the
/// file and the field.
std::shared_ptr<const intent::IntentionModel> loadModelFile(const QString& file);

/// The dialog text for an error from loading `file`.
QString describeModelError(const std::exception& error, const QString& file);

}  // namespace intentscope::widgets
