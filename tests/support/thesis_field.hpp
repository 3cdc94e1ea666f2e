#pragma once
// The thesis's field (500 m square, 5 m cells), which most planner tests fly in.
#include "world/field.hpp"

namespace uavca::testing_support {

inline const Field kThesisField{500.0, 5.0};

}  // namespace uavca::testing_support
