#pragma once
// proto MaterialLaw <-> core sph::Material (only when the core material header exists).
#include "sphcut/v1/cutting.pb.h"

#include "core/sph/material.hpp"

namespace sphcut::server {

/// Core material from a proto law; zero optional fields take their documented defaults.
sph::Material to_core_material(const v1::MaterialLaw& law);
/// Proto law from a core material (for MaterialService and canonical hashing).
v1::MaterialLaw to_proto_material(const sph::Material& m);

}  // namespace sphcut::server
