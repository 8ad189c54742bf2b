// A step named by meaning (trace.h's StepName) in the interface's language: the lesson
// engine's step text and the player's headings both name steps so (step_names.cpp).
#pragma once

#include <string>

#include "shadelab/language.h"
#include "shadelab/trace.h"

namespace shadelab {

// English as to_string(name) ("scanline y = 12 of triangle 3 of object 1"); Japanese, also
// for ja+en (a name has room for one language), "物体 1 の三角形 3 の走査線 y = 12",
// "画素 (25, 19)".
std::string to_string(const StepName& name, Language l);

}  // namespace shadelab
