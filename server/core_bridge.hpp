#pragma once
// Which core stages this build links. The core layers were written in parallel with the
// server, so server/CMakeLists.txt defines SPHCUT_HAVE_SPH_RUN, SPHCUT_HAVE_MATERIALS,
// SPHCUT_HAVE_FIT and SPHCUT_HAVE_MILLING only when the stage's header AND source exist; a
// missing stage is compiled out and its RPCs answer FAILED_PRECONDITION saying so.
