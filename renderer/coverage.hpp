// coverage.hpp: the mean coverage of a shell, for the anti-aliased fur function. A
// pixel that holds many sub-pixel strands should show the fraction of its area that
// is strand, which depends only on the layer's threshold: 1 - F(m), where F is the
// distribution of |sin a + sin b| / 2 over a full period and m the threshold's
// smoothstep midpoint. Computed once on the CPU, passed to the shaders as 33 samples.
#pragma once

#include <array>

namespace furlab {

// Entry i: the fraction of the (a, b) period where |sin a + sin b| / 2 > i / 32.
const std::array<float, 33>& mean_coverage_table();

}  // namespace furlab
