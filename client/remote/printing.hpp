#pragma once
// How the CLI shows service resources: a readable table, or JSON (the proto's JSON mapping).
#include <string>

#include "client/remote/session.hpp"

namespace sphcut::cli {

/// Proto message as indented JSON (field names as in the .proto).
std::string to_json_text(const google::protobuf::Message& message);

void print_job(const v1::Job& job, bool json);
void print_job_line(const v1::Job& job);  // one line: name, state, progress, what
void print_coefficient_set(const v1::CoefficientSet& set, bool json);
void print_remote_prediction(const v1::PredictForcesResponse& prediction, bool json);

/// Streams WatchJob with a progress bar on stderr until the job ends; returns its final state.
/// Throws the job's error (check()) when it failed or was cancelled.
v1::Job watch_job(Session& session, const std::string& name);

}  // namespace sphcut::cli
