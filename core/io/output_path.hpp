#pragma once
// Output paths checked before the work that fills them: a PNG or JSON named on the command line
// that cannot be written should fail in the first second, not after an hour of simulation.
#include <string>

namespace sphcut::io {

/// Throws InvalidArgument(field, "cannot write '<path>': <reason>") unless `path` can be opened
/// for writing now. An existing file is left as it is; one that did not exist is removed again.
/// An empty path (no output asked for) passes.
void require_writable_output(const std::string& field, const std::string& path);

}  // namespace sphcut::io
