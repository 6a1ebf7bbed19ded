#pragma once
// Turning engine errors into sentences for people (the engine only gives codes and details).

#include <QString>

#include "headset/common/Error.h"

namespace plumb {

/// "Cannot read 'model.ifc': the file is truncated ... " and what to do about it.
QString userMessage(const Error& error);

}  // namespace plumb
