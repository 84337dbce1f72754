#include "server/status_mapping.hpp"

#include <spdlog/spdlog.h>

#include "core/common/error.hpp"

namespace sphcut::server {

grpc::Status to_status(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const InvalidArgument& x) {
    return {grpc::StatusCode::INVALID_ARGUMENT, x.what()};
  } catch (const NotFound& x) {
    return {grpc::StatusCode::NOT_FOUND, x.what()};
  } catch (const FailedPrecondition& x) {
    return {grpc::StatusCode::FAILED_PRECONDITION, x.what()};
  } catch (const Cancelled& x) {
    return {grpc::StatusCode::CANCELLED, x.what()};
  } catch (const BudgetExhausted& x) {
    return {grpc::StatusCode::RESOURCE_EXHAUSTED, x.what()};
  } catch (const QueueFull& x) {
    return {grpc::StatusCode::RESOURCE_EXHAUSTED, x.what()};
  } catch (const NumericalFailure& x) {
    return {grpc::StatusCode::INTERNAL, std::string("numerical failure: ") + x.what()};
  } catch (const std::exception& x) {
    spdlog::error("unexpected error: {}", x.what());
    return {grpc::StatusCode::INTERNAL, x.what()};
  } catch (...) {
    spdlog::error("unexpected non-standard exception");
    return {grpc::StatusCode::INTERNAL, "unknown error"};
  }
}

v1::JobError to_job_error(std::exception_ptr e) {
  const grpc::Status s = to_status(e);
  v1::JobError err;
  err.set_code(static_cast<int>(s.error_code()));
  err.set_message(s.error_message());
  return err;
}

}  // namespace sphcut::server
