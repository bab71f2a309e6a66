#pragma once
// Checkpoint state of a PointArrays (every per-point material array), for the bodies'
// visit_state (solver/state_visitor.hpp).
#include <string>

#include "materials/point_arrays.hpp"
#include "solver/state_visitor.hpp"

namespace bastion {

void visit_point_arrays(StateVisitor& v, const std::string& prefix, PointArrays& a);

}  // namespace bastion
