// The built-in default domain of `ricciquad demo`: the paper's rectangle with two circular holes.
#pragma once
#include <string>

#include "ricciquad/domain/domain.h"

namespace rq {

/// Domain spec JSON (same as examples/rect-holes-4.json): [0,4]×[0,2] with holes of radius 0.4
/// at (1,1) and (3,1), about 10,500 vertices, 4 interior cones of valence 5, corners "none".
std::string default_domain_json();

/// default_domain_json() parsed.
DomainSpec default_domain_spec();

}  // namespace rq
