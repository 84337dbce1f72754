#pragma once
// A characterisation = an SPH sweep over feeds + one fit. Pure functions of their inputs (the
// job executor runs them; the coefficient service uses the hash as the cache key).
#include <string>
#include <vector>

#include "server/orthogonal_runner.hpp"
#include "sphcut/v1/coefficients_types.pb.h"
#include "sphcut/v1/jobs.pb.h"

namespace sphcut::server {

/// 64-bit FNV-1a of `bytes`, as 16 lowercase hex digits.
std::string fnv1a64_hex(const std::string& bytes);

/// Canonical JSON (sorted keys, feeds sorted) of everything that determines the coefficients:
/// resolved material law, edge, feeds, speed, solver version, runner name, plus `runner_detail`
/// (the runner's canonical text of each feed's run: every solver setting; empty for user data).
std::string canonical_characterization_json(const v1::CharacterizeSpec& spec, const std::string& runner,
                                            const std::vector<std::string>& runner_detail = {});

/// Cache key of a characterisation run by `runner` (its canonical run texts included).
std::string characterization_hash(const v1::CharacterizeSpec& spec, const OrthogonalRunner& runner);

/// Name-and-hash of user-supplied data (Fit): fnv1a64_hex of the canonical JSON with `label`.
std::string data_hash(const v1::CharacterizeSpec& spec, const std::string& label);

/// Speed with its default applied (0 -> 10 m/s).
double characterization_speed_m_per_s(const v1::CharacterizeSpec& spec);

/// Realisations per feed with the default applied (0 -> 1).
int characterization_realisations(const v1::CharacterizeSpec& spec);

/// The orthogonal run of the sweep at `feed_um`, realisation `realisation` (its seed is
/// solver.realisation_seed + realisation).
v1::OrthogonalSpec feed_run_spec(const v1::CharacterizeSpec& spec, double feed_um, int realisation = 0);

/// Size limits of one characterisation: the feeds of its fit, and its runs (feeds x realisations).
inline constexpr int kMaxCharacterizationFeeds = 50;
inline constexpr long kMaxCharacterizationRuns = 2000;

/// Throws InvalidArgument naming the field: >= 2 distinct feeds, at most kMaxCharacterizationFeeds,
/// realisations in [0, 1000], at most kMaxCharacterizationRuns runs, each run spec valid.
void validate_characterization(const v1::CharacterizeSpec& spec, const OrthogonalRunner& runner);

/// Fits Kte, Kre, Ktc, Kfc and phi_c, tau_s, beta_a (study::fit_ensemble) from `runs` at >= 2
/// feeds (forces per mm width), feed-major (feed 0 realisations 0..N-1, feed 1, ...): on each
/// feed's mean Fc, Ft, hc; ensemble_error holds the standard errors over the N per-realisation
/// fits (NaN for N = 1). The samples are all runs; the caller adds name and provenance.
v1::CoefficientSet fit_ensemble(const std::vector<v1::OrthogonalResult>& runs, int realisations, double rake_deg);

}  // namespace sphcut::server
