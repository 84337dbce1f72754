#ifdef SPHCUT_HAVE_REMOTE
#include "client/commands/orthogonal_remote.hpp"

#include "client/cli_support.hpp"
#include "client/remote/printing.hpp"
#include "client/remote/session.hpp"
#include "core/common/error.hpp"
#include "server/cutting_convert.hpp"

namespace sphcut::cli {

void run_orthogonal_remote(const sph::OrthogonalSpec& spec, const RemoteRunOptions& o) {
  const OutputFormat format = parse_format(o.format);
  if (format == OutputFormat::kCsv) throw InvalidArgument("--format", "table | json with --server");
  SessionOptions so;
  so.server = o.server;
  Session session(so);
  v1::CreateJobRequest req;
  *req.mutable_job()->mutable_orthogonal() = server::to_proto_spec(spec);
  req.set_request_id(o.request_id);
  v1::Job job;
  check(session.jobs().CreateJob(make_context().get(), req, &job));
  print_job(watch_job(session, job.name()), format == OutputFormat::kJson);
}

}  // namespace sphcut::cli
#endif  // SPHCUT_HAVE_REMOTE
