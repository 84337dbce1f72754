// `sphcut jobs submit|get|list|watch|cancel`: orthogonal SPH jobs on a sphcutd (--server) or the
// in-process service (default; jobs run while the command lives, so submit waits unless --detach).
//   sphcut jobs submit --material AA7075-T6 --feed-um 100 --edge-radius-um 20 --server localhost:50051
//   sphcut jobs watch jobs/3 --server localhost:50051
#ifdef SPHCUT_HAVE_REMOTE
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "client/cli_support.hpp"
#include "client/command_registry.hpp"
#include "client/commands/cut_flags.hpp"
#include "client/remote/printing.hpp"
#include "client/remote/session.hpp"
#include "core/common/error.hpp"

namespace sphcut::cli {
namespace {

struct JobsOptions {
  SessionOptions session;
  CutFlags cut;
  double feed_um = 100;
  std::string request_id, name, state, format = "table";
  bool detach = false;
  int page_size = 50;
};

bool json_of(const JobsOptions& o) { return parse_table_or_json(o.format) == OutputFormat::kJson; }

void run_submit(JobsOptions o) {
  const bool json = json_of(o);  // bad input is refused before a job exists
  Session session(o.session);
  v1::CreateJobRequest req;
  *req.mutable_job()->mutable_orthogonal() = to_orthogonal_spec(o.cut, o.feed_um);
  req.set_request_id(o.request_id);
  v1::Job job;
  with_cut_flag_names([&] { check(session.jobs().CreateJob(make_context().get(), req, &job)); });
  if (!o.detach) job = watch_job(session, job.name());
  print_job(job, json);
}

void run_get(const JobsOptions& o) {
  const bool json = json_of(o);
  Session session(o.session);
  v1::GetJobRequest req;
  req.set_name(o.name);
  v1::Job job;
  check(session.jobs().GetJob(make_context().get(), req, &job));
  print_job(job, json);
}

v1::JobState parse_state(const std::string& text) {
  if (text.empty()) return v1::JOB_STATE_UNSPECIFIED;
  v1::JobState s;
  if (text == "UNSPECIFIED" || !v1::JobState_Parse("JOB_STATE_" + text, &s))  // UNSPECIFIED: no --state
    throw InvalidArgument("--state", "must be one of QUEUED, RUNNING, SUCCEEDED, FAILED, CANCELLED, got '" + text + "'");
  return s;
}

void run_list(const JobsOptions& o) {
  require_in_range("--page-size", o.page_size, 1, 1000);  // the API's 0 (its default page) is not typed
  const bool json = json_of(o);
  v1::ListJobsRequest req;
  req.set_state(parse_state(o.state));
  Session session(o.session);
  req.set_page_size(o.page_size);
  v1::ListJobsResponse page;
  check(session.jobs().ListJobs(make_context().get(), req, &page));
  if (json) {
    std::cout << to_json_text(page);
    return;
  }
  for (const auto& job : page.jobs()) print_job_line(job);
  if (!page.next_page_token().empty()) std::cout << "(more: jobs after " << page.next_page_token() << ")\n";
}

void run_watch(const JobsOptions& o) {
  const bool json = json_of(o);
  Session session(o.session);
  print_job(watch_job(session, o.name), json);
}

void run_cancel(JobsOptions o) {
  o.session.run_jobs = false;  // a queued job is cancelled in the store directly
  const bool json = json_of(o);  // before the job is cancelled
  Session session(o.session);
  v1::CancelJobRequest req;
  req.set_name(o.name);
  v1::Job job;
  check(session.jobs().CancelJob(make_context().get(), req, &job));
  // Cancelling is idempotent (the API returns a finished job as it is), but a person asked for it.
  if (job.state() == v1::JOB_STATE_SUCCEEDED || job.state() == v1::JOB_STATE_FAILED)
    std::cerr << "note: " << job.name() << " had already finished ("
              << v1::JobState_Name(job.state()).substr(std::string("JOB_STATE_").size())
              << "): nothing was cancelled\n";
  print_job(job, json);
}

void setup_jobs(CLI::App& app) {
  auto* cmd = app.add_subcommand("jobs", "orthogonal SPH jobs on the service (local or --server)");
  cmd->require_subcommand(1);
  auto o = std::make_shared<JobsOptions>();
  auto common = [o](CLI::App* sub) {
    add_session_options(sub, o->session);
    sub->add_option("--format", o->format, "table | json")->capture_default_str();
  };
  auto* submit = cmd->add_subcommand("submit", "queue one orthogonal cutting run");
  common(submit);
  add_cut_flags(submit, o->cut);
  submit->add_option("--feed-um", o->feed_um, "uncut chip thickness, um")->capture_default_str();
  submit->add_option("--request-id", o->request_id, "idempotency key: resubmitting it returns the same job");
  submit->add_flag("--detach", o->detach, "return once queued (local mode: runs at the next command)");
  submit->callback([o] { run_submit(*o); });
  for (auto [name, help] : {std::pair{"get", "show one job"}, {"watch", "follow a job with a progress bar"},
                            {"cancel", "cancel a queued or running job"}}) {
    auto* sub = cmd->add_subcommand(name, help);
    common(sub);
    sub->add_option("name", o->name, "job name, jobs/{id}")->required();
  }
  cmd->get_subcommand("get")->callback([o] {
    o->session.run_jobs = false;
    run_get(*o);
  });
  cmd->get_subcommand("watch")->callback([o] {
    o->session.names_a_job = true;
    run_watch(*o);
  });
  cmd->get_subcommand("cancel")->callback([o] { run_cancel(*o); });
  auto* list = cmd->add_subcommand("list", "list jobs, oldest first");
  common(list);
  list->add_option("--state", o->state, "QUEUED | RUNNING | SUCCEEDED | FAILED | CANCELLED");
  list->add_option("--page-size", o->page_size, "jobs per page, in [1, 1000]")->capture_default_str();
  list->callback([o] {
    o->session.run_jobs = false;
    run_list(*o);
  });
}

const CommandRegistrar reg{"jobs", setup_jobs};

}  // namespace
}  // namespace sphcut::cli
#endif  // SPHCUT_HAVE_REMOTE
