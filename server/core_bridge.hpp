#pragma once
// Which core stages this build links. The core layers are written in parallel with the server;
// a stage whose header is absent is compiled out and its RPCs answer FAILED_PRECONDITION.
#if __has_include("core/sph/cutting/orthogonal_run.hpp")
#define SPHCUT_HAVE_SPH_RUN 1
#endif
#if __has_include("core/sph/material.hpp")
#define SPHCUT_HAVE_MATERIALS 1
#endif
#if __has_include("core/coeff/orthogonal_fit.hpp")
#define SPHCUT_HAVE_FIT 1
#endif
#if __has_include("core/milling/prediction.hpp")
#define SPHCUT_HAVE_MILLING 1
#endif
