#pragma once
// Orthogonal cutting specs between the API (sphcut.v1) and the core (sph::OrthogonalSpec), both
// ways, and core validation with errors that name the proto field a client sent.
#include <string>

#include "core/sph/cutting/orthogonal_spec.hpp"
#include "sphcut/v1/cutting.pb.h"

namespace sphcut::server {

/// The core spec a proto spec means: unset fields (zero, "", an absent one-field oneof) take
/// the core defaults. Throws InvalidArgument naming the proto field for an unknown enum string
/// ("solver.kernel", "solver.artificial_stress_form"). Does not range-check (validate_spec does).
sph::OrthogonalSpec to_core_spec(const v1::OrthogonalSpec& spec);

/// sph::validate(to_core_spec(spec)), rethrown with the field as the proto path a client sent
/// ("solver.cfl", "solver.conduction", "edge.rake_deg", "custom_material.jc_a_pa").
void validate_spec(const v1::OrthogonalSpec& spec);

/// The proto path of a core field name ("velocity_scale" -> "solver.velocity_scale").
std::string proto_field_name(const std::string& core_field);

/// The proto settings of a core spec: only the fields that differ from the core defaults are
/// set, so an unchanged option follows the server's own default (to_core_spec inverts it).
v1::SolverSettings to_proto_solver_settings(const sph::OrthogonalSpec& spec);

/// The whole proto spec of a core spec (material by name or as a custom law, edge, feed, speed,
/// to_proto_solver_settings): what `sphcut orthogonal run --server` sends.
v1::OrthogonalSpec to_proto_spec(const sph::OrthogonalSpec& spec);

}  // namespace sphcut::server
