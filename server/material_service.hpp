#pragma once
// sphcut.v1.MaterialService: the built-in material laws.
#include "sphcut/v1/materials.grpc.pb.h"

namespace sphcut::server {

class MaterialServiceImpl final : public v1::MaterialService::Service {
 public:
  grpc::Status ListMaterials(grpc::ServerContext*, const v1::ListMaterialsRequest*,
                             v1::ListMaterialsResponse*) override;
};

}  // namespace sphcut::server
