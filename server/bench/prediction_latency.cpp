// sphcut_latency: round-trip latency of cached milling predictions against a running sphcutd.
//   sphcut_latency --server 127.0.0.1:50051 --requests 500     (needs a cached AA7075-T6 r20 set)
// Prints p50/p90/p99 in ms and the server-side model time, so the RPC overhead is visible.
#include <CLI/CLI.hpp>
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "sphcut/v1/milling.grpc.pb.h"

int main(int argc, char** argv) {
  std::string server = "127.0.0.1:50051", material = "AA7075-T6", model = "analytic";
  int requests = 500;
  double edge_radius_um = 20;
  CLI::App app{"sphcut_latency: p50 latency of cached predictions"};
  app.add_option("--server", server);
  app.add_option("--requests", requests);
  app.add_option("--material", material);
  app.add_option("--edge-radius-um", edge_radius_um);
  app.add_option("--model", model, "analytic | zmap");
  CLI11_PARSE(app, argc, argv);

  auto stub = sphcut::v1::MillingService::NewStub(grpc::CreateChannel(server, grpc::InsecureChannelCredentials()));
  sphcut::v1::PredictForcesRequest req;  // seed Table 6 case
  req.set_material_name(material);
  req.mutable_edge()->set_edge_radius_um(edge_radius_um);
  req.mutable_cutter()->set_type("ball");
  req.mutable_cutter()->set_diameter_mm(8);
  req.mutable_cutter()->set_flutes(2);
  req.mutable_cutter()->set_helix_deg(30);
  req.set_feed_per_tooth_mm(0.15);
  req.set_axial_depth_mm(2);
  req.set_slope_deg(15);
  req.set_model(model);
  std::vector<double> ms, model_ms;
  for (int i = 0; i < requests + 10; ++i) {  // first 10 warm the connection
    grpc::ClientContext ctx;
    sphcut::v1::PredictForcesResponse out;
    const auto t0 = std::chrono::steady_clock::now();
    const grpc::Status s = stub->PredictForces(&ctx, req, &out);
    const double dt = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!s.ok()) {
      std::fprintf(stderr, "PredictForces: %s\n", s.error_message().c_str());
      return 1;
    }
    if (i >= 10) {
      ms.push_back(dt);
      model_ms.push_back(out.elapsed_ms());
    }
  }
  auto pct = [](std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(p * (v.size() - 1))];
  };
  std::printf("%d cached predictions (%s) over %s: p50 %.3f ms, p90 %.3f ms, p99 %.3f ms; model p50 %.3f ms\n",
              requests, model.c_str(), server.c_str(), pct(ms, 0.5), pct(ms, 0.9), pct(ms, 0.99), pct(model_ms, 0.5));
  return 0;
}
