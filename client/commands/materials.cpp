// `sphcut materials list`: the built-in material laws (shared/reference §1) the solver knows by
// name, as a table or JSON.
//   sphcut materials list
//   sphcut materials list --format json
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "client/cli_support.hpp"
#include "client/command_registry.hpp"
#include "core/sph/material.hpp"

namespace sphcut::cli {
namespace {

struct MaterialsListOptions {
  std::string format = "table";
};

std::string softening_text(const sph::Material& m) {
  if (!m.jc.tanh.enabled) return "-";
  char buf[96];
  std::snprintf(buf, sizeof buf, "tanh a=%g b=%g c=%g d=%g", m.jc.tanh.a, m.jc.tanh.b, m.jc.tanh.c, m.jc.tanh.d);
  return buf;
}

nlohmann::json to_json(const sph::Material& m) {
  nlohmann::json j = {{"name", m.name},
          {"jc", {{"a_mpa", m.jc.a_pa / 1e6}, {"b_mpa", m.jc.b_pa / 1e6}, {"n", m.jc.n}, {"c", m.jc.c},
                  {"m", m.jc.m}, {"tm_k", m.jc.tm_k}, {"tr_k", m.jc.tr_k}, {"eps_rate0_per_s", m.jc.eps_rate0_per_s}}},
          {"youngs_gpa", m.youngs_pa / 1e9},
          {"poisson", m.poisson},
          {"density_kg_m3", m.density_kg_m3},
          {"cp_j_per_kg_k", m.cp_j_per_kg_k},
          {"conductivity_w_per_m_k", m.conductivity_w_per_m_k},
          {"taylor_quinney", m.taylor_quinney},
          {"sound_speed_m_per_s", m.sound_speed_m_per_s()},
          {"source", m.source}};
  if (m.jc.tanh.enabled)
    j["jc"]["tanh"] = {{"a", m.jc.tanh.a}, {"b", m.jc.tanh.b}, {"c", m.jc.tanh.c}, {"d", m.jc.tanh.d}};
  if (m.hugoniot_given)  // what --eos mie_gruneisen runs with
    j["mie_gruneisen"] = {{"hugoniot_s", m.mg_s}, {"gruneisen_gamma0", m.mg_gamma0}};
  return j;
}

void run_materials_list(const MaterialsListOptions& o) {
  const auto& lib = sph::material_library();
  const OutputFormat format = parse_format(o.format);
  if (format == OutputFormat::kCsv) {
    std::printf("name,a_mpa,b_mpa,n,c,m,tm_k,tr_k,youngs_gpa,poisson,density_kg_m3,cp_j_per_kg_k,conductivity_w_per_m_k,"
                "tanh_a,tanh_b,tanh_c,tanh_d\n");
    for (const auto& m : lib) {
      std::printf("%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g", m.name.c_str(), m.jc.a_pa / 1e6,
                  m.jc.b_pa / 1e6, m.jc.n, m.jc.c, m.jc.m, m.jc.tm_k, m.jc.tr_k, m.youngs_pa / 1e9, m.poisson,
                  m.density_kg_m3, m.cp_j_per_kg_k, m.conductivity_w_per_m_k);
      if (m.jc.tanh.enabled)
        std::printf(",%.6g,%.6g,%.6g,%.6g\n", m.jc.tanh.a, m.jc.tanh.b, m.jc.tanh.c, m.jc.tanh.d);
      else
        std::printf(",,,,\n");
    }
    return;
  }
  if (format == OutputFormat::kJson) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& m : lib) out.push_back(to_json(m));
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("%-16s %7s %7s %5s %6s %5s %6s %5s %6s %5s %6s %5s %6s  %-30s  %s\n", "name", "A_MPa", "B_MPa", "n", "C",
              "m", "Tm_K", "Tr_K", "E_GPa", "nu", "rho", "cp", "k", "softening", "source");
  for (const auto& m : lib)
    std::printf("%-16s %7.1f %7.1f %5.3f %6.4f %5.2f %6.0f %5.0f %6.1f %5.3f %6.0f %5.0f %6.1f  %-30s  %s\n",
                m.name.c_str(), m.jc.a_pa / 1e6, m.jc.b_pa / 1e6, m.jc.n, m.jc.c, m.jc.m, m.jc.tm_k, m.jc.tr_k,
                m.youngs_pa / 1e9, m.poisson, m.density_kg_m3, m.cp_j_per_kg_k, m.conductivity_w_per_m_k,
                softening_text(m).c_str(), m.source.c_str());
}

void setup_materials(CLI::App& app) {
  auto* cmd = app.add_subcommand("materials", "built-in material laws (Johnson-Cook, elastic, thermal)");
  cmd->require_subcommand(1);
  auto o = std::make_shared<MaterialsListOptions>();
  auto* list = cmd->add_subcommand("list", "list the built-in materials");
  list->add_option("--format", o->format, "table | json | csv")->capture_default_str();
  list->callback([o] { run_materials_list(*o); });
}

const CommandRegistrar reg{"materials", setup_materials};

}  // namespace
}  // namespace sphcut::cli
