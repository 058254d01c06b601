#pragma once
// The Scene panel's parameters: the study layer's tables of the scene's system (study/parameters.h).
#include "study/parameters.h"

namespace ambient::viewer {

using study::Choice;
using study::Parameter;
using study::sceneChoices;
using study::sceneParameters;
using study::setsInitialState;

}  // namespace ambient::viewer
