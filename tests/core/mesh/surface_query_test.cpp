// SurfaceQuery under faults: Embree's failures surface as exceptions, never as a scene that
// crashes its first query.
#include "core/mesh/surface_query.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <fstream>
#include <new>
#include <string>

#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

// Virtual memory of this process now, bytes (VmSize of /proc/self/status).
long long addressSpaceInUse() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmSize:", 0) == 0) return std::stoll(line.substr(7)) * 1024;
  }
  return -1;
}

// Regression: with the address space exhausted Embree's BVH build failed silently and the
// first closest-point query jumped to address -1 (SIGSEGV); found by running `dkgrasp analyze`
// on a 4-million-triangle sphere under `prlimit --as=1G`. The build now throws bad_alloc
// (exit 1, "out of memory", in the binary).
TEST(SurfaceQueryTest, OutOfMemoryIsBadAlloc) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer cannot run under an address-space limit";
#endif
  const TriangleMesh mesh = test::makeUvSphere(700, 700);  // ~1M triangles: ~100 MB of BVH
  // Enough for the copies SurfaceQuery makes (mesh, face normals: ~50 MB) and Embree's input
  // buffers (~20 MB), not for the BVH, so that the build itself runs out.
  // (Before the fix, any margin from 60 to 150 MB crashed.)
  constexpr long long kMarginMb = 80;
  const SurfaceQuery small(test::makeCube());
  EXPECT_GE(small.closestPoint(Eigen::Vector3d(2, 0, 0)).triangle, 0);

  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_AS, &saved), 0);
  const long long in_use = addressSpaceInUse();
  ASSERT_GT(in_use, 0);
  rlimit tight = saved;
  tight.rlim_cur = static_cast<rlim_t>(in_use + (kMarginMb << 20));
  ASSERT_EQ(::setrlimit(RLIMIT_AS, &tight), 0);
  bool threw = false;
  try {
    const SurfaceQuery query(mesh);
    // Were the limit too loose to fail, the query must still work.
    EXPECT_GE(query.closestPoint(Eigen::Vector3d(2, 0, 0)).triangle, 0);
  } catch (const std::bad_alloc&) {
    threw = true;
  }
  ASSERT_EQ(::setrlimit(RLIMIT_AS, &saved), 0);
  EXPECT_TRUE(threw) << kMarginMb << " MB should not hold the BVH of a million triangles";
}

}  // namespace
}  // namespace dk
