// The small LU inverse against the LAPACK it copies, bit for bit, and against the identity. It is
// what Simbody's lapackInverse() runs (scripts/build-simbody.sh), so any difference from the
// library would move every trajectory with a floating base.
#include "hydroleg/util/small_lu_inverse.h"

#include "approx.h"

#include <SimTKcommon.h>
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

namespace {

enum class Kind { Normal, Scaled, Inertia, Sparse };

/// A random N x N matrix, column-major: standard normal entries; or rows scaled by 10^-3..10^3
/// (large pivots away from the diagonal); or M Mᵀ + I, as an articulated inertia is; or a third
/// of the entries exactly zero (the zero tests and signed zeros of DTRSM and DTRMV), one in ten
/// of those with a zero row (singular).
template <int N>
void fill(std::mt19937_64& rng, Kind kind, double* a) {
    std::normal_distribution<double> normal;
    for (int i = 0; i < N * N; ++i) a[i] = normal(rng);
    if (kind == Kind::Scaled)
        for (int i = 0; i < N; ++i) {
            const double s = std::pow(10.0, int(rng() % 7) - 3);
            for (int j = 0; j < N; ++j) a[i + j * N] *= s;
        }
    if (kind == Kind::Inertia) {
        double m[N * N];
        std::memcpy(m, a, sizeof m);
        for (int i = 0; i < N; ++i)
            for (int j = 0; j < N; ++j) {
                double s = i == j ? 1.0 : 0.0;
                for (int k = 0; k < N; ++k) s += m[i + k * N] * m[j + k * N];
                a[i + j * N] = s;
            }
    }
    if (kind == Kind::Sparse) {
        for (int i = 0; i < N * N; ++i)
            if (rng() % 3 == 0) a[i] = 0.0;
        if (rng() % 10 == 0) {  // one matrix in ten with a zero row: singular at any size
            const int r = int(rng() % N);
            for (int j = 0; j < N; ++j) a[r + j * N] = 0.0;
        }
    }
}

/// LAPACK's own inverse, called as Simbody calls it (SimTK::Lapack: DGETRF, then DGETRI with an
/// N-long workspace): true and a replaced, or false where it reports a zero pivot.
template <int N>
bool lapackInverse(double* a) {
    int ipiv[N], info = 0;
    double work[N];
    SimTK::Lapack::getrf<double>(N, N, a, N, ipiv, info);
    if (info != 0) return false;
    SimTK::Lapack::getri<double>(N, a, N, ipiv, work, N, info);
    return info == 0;
}

struct Tally {
    int compared = 0, singular = 0, differ = 0;
};

template <int N>
Tally compare(std::mt19937_64& rng, Kind kind, int trials) {
    Tally t;
    for (int k = 0; k < trials; ++k) {
        double ours[N * N], lib[N * N];
        fill<N>(rng, kind, ours);
        std::memcpy(lib, ours, sizeof ours);
        const bool lib_ok = lapackInverse<N>(lib);
        const bool ours_ok = hydroleg_small_lu::invertLikeLapack<N>(ours);
        if (lib_ok != ours_ok) {
            ++t.differ;
            continue;
        }
        if (!lib_ok) {
            ++t.singular;
            continue;
        }
        ++t.compared;
        for (int i = 0; i < N * N; ++i)
            if (!hydroleg::test::sameBits(ours[i], lib[i])) {
                ++t.differ;
                break;
            }
    }
    return t;
}

template <int N>
void checkSize(std::mt19937_64& rng) {
    for (Kind kind : {Kind::Normal, Kind::Scaled, Kind::Inertia, Kind::Sparse}) {
        const Tally t = compare<N>(rng, kind, 4000);
        INFO("N = " << N << ", kind " << int(kind));
        CHECK(t.differ == 0);
        CHECK(t.compared > 1000);
        if (kind == Kind::Sparse) CHECK(t.singular > 100);  // the zero-pivot path was met
    }
}

}  // namespace

TEST_CASE("the small LU inverse is LAPACK's DGETRF + DGETRI bit for bit, and reports the same zero pivots") {
    std::mt19937_64 rng(20261224);
    checkSize<2>(rng);
    checkSize<3>(rng);
    checkSize<4>(rng);
    checkSize<5>(rng);
    checkSize<6>(rng);
    checkSize<7>(rng);
    checkSize<12>(rng);
}

TEST_CASE("the small LU inverse is an inverse: A times it is the identity to rounding") {
    std::mt19937_64 rng(7);
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
        double a[36], inv[36];
        fill<6>(rng, Kind::Inertia, a);  // well conditioned: eigenvalues >= 1
        std::memcpy(inv, a, sizeof a);
        REQUIRE(hydroleg_small_lu::invertLikeLapack<6>(inv));
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                double s = 0;
                for (int l = 0; l < 6; ++l) s += a[i + l * 6] * inv[l + j * 6];
                worst = std::max(worst, std::abs(s - (i == j ? 1.0 : 0.0)));
            }
    }
    CHECK(worst < 1e-12);  // observed about 1e-14
    CHECK(worst > 0);      // a product that came out exact everywhere would mean nothing was computed
}

TEST_CASE("Simbody's lapackInverse of a 6x6 gives LAPACK's bits, and still refuses a singular matrix") {
    std::mt19937_64 rng(11);
    int differ = 0;
    for (int k = 0; k < 2000; ++k) {
        SimTK::Mat66 m;
        double lib[36];
        fill<6>(rng, k % 2 ? Kind::Inertia : Kind::Scaled, lib);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) m(i, j) = lib[i + j * 6];
        REQUIRE(lapackInverse<6>(lib));
        const SimTK::Mat66 inv = SimTK::lapackInverse(m);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                if (!hydroleg::test::sameBits(inv(i, j), lib[i + j * 6])) ++differ;
    }
    CHECK(differ == 0);
    SimTK::Mat66 singular(1.0);
    singular(3, 3) = 0.0;
    singular(3, 4) = 0.0;
    singular(4, 3) = 0.0;
    singular(4, 4) = 0.0;
    CHECK_THROWS_WITH(SimTK::lapackInverse(singular), doctest::Contains("singular"));
}
