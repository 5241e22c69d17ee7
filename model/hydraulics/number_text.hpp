#pragma once
// Numbers in messages: 6 significant digits ("%.6g"), so small and large values both read well.
#include "core/number_text.hpp"

namespace wetdem::hydraulics {
using wetdem::number_text;
} // namespace wetdem::hydraulics
