// coverage.cpp: the mean-coverage table (see header), by integrating over a fine grid.
#include "renderer/coverage.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace furlab {

const std::array<float, 33>& mean_coverage_table() {
    static const std::array<float, 33> table = [] {
        constexpr int kGrid = 512;  // samples per period and axis: table error < 0.5%
        std::vector<int> histogram(33 * 16, 0);
        const double step = 2.0 * std::numbers::pi / kGrid;
        for (int i = 0; i < kGrid; ++i)
            for (int j = 0; j < kGrid; ++j) {
                double u = std::abs(std::sin((i + 0.5) * step) + std::sin((j + 0.5) * step)) / 2.0;
                int bin = static_cast<int>(u * 32 * 16);
                ++histogram[static_cast<size_t>(std::min(bin, 33 * 16 - 1))];
            }
        std::array<float, 33> t{};
        // Fraction above i/32: sum the bins from i*16 up.
        long above = 0;
        for (int b = 33 * 16 - 1; b >= 0; --b) {
            above += histogram[static_cast<size_t>(b)];
            if (b % 16 == 0) t[static_cast<size_t>(b / 16)] = static_cast<float>(above) / (kGrid * kGrid);
        }
        return t;
    }();
    return table;
}

}  // namespace furlab
