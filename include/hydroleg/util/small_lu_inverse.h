#ifndef HYDROLEG_UTIL_SMALL_LU_INVERSE_H
#define HYDROLEG_UTIL_SMALL_LU_INVERSE_H

// The inverse of a small dense matrix by LU with partial pivoting, computed with exactly the
// floating-point operations, in exactly the order, of reference LAPACK 3.11's DGETRF + DGETRI
// (Debian's liblapack3 and libblas3) for N < 64, where both take their unblocked paths: DGETRF2's
// recursive split, DLASWP, DTRSM, DGEMM; then DTRTI2, DTRMV, DSCAL, DGEMV and DSWAP. Same
// operations, same order, no fused multiply-add: the same bits, at a fifth of the instructions of
// the library calls (2.1k against 11.6k for a 6x6, docs/performance.md), which go to argument
// checks and calls.
//
// Simbody inverts the floating base's 6x6 articulated inertia with LAPACK every time it
// realizes accelerations; scripts/build-simbody.sh copies this header into Simbody and
// routes its lapackInverse() through it. It includes nothing of Simbody or of hydroleg and is
// C++11, as Simbody is. tests/util/test_small_lu_inverse.cpp holds it bit for bit to the library.
//
// invertLikeLapack<N>(a): a is N x N, column-major, overwritten with its inverse. Returns false,
// with a left in an unspecified state, where LAPACK would report a zero pivot (INFO > 0): the
// caller then asks LAPACK itself, so a singular matrix is reported exactly as before.

namespace hydroleg_small_lu {

// DGETRF2 on the M x NC block at a (leading dimension LDA), pivots 0-based into ipiv; the sizes
// are template arguments so that the recursion and its loops unroll.
template <int LDA, int M, int NC, bool OneRow = (M == 1), bool OneColumn = (NC == 1)>
struct Factor {
    static bool run(double* a, int* ipiv) {  // the recursive split
        const int n1 = (M < NC ? M : NC) / 2, n2 = NC - n1, k = M < NC ? M : NC;
        if (!Factor<LDA, M, n1>::run(a, ipiv)) return false;
        double* a12 = a + n1 * LDA;
        for (int i = 0; i < n1; ++i)  // DLASWP on [A12; A22]
            if (ipiv[i] != i)
                for (int j = 0; j < n2; ++j) {
                    const double t = a12[i + j * LDA];
                    a12[i + j * LDA] = a12[ipiv[i] + j * LDA];
                    a12[ipiv[i] + j * LDA] = t;
                }
        for (int j = 0; j < n2; ++j)  // DTRSM, left, lower, unit: A12 := inv(L11) A12
            for (int kk = 0; kk < n1; ++kk)
                if (a12[kk + j * LDA] != 0.0)
                    for (int i = kk + 1; i < n1; ++i)
                        a12[i + j * LDA] = a12[i + j * LDA] - a12[kk + j * LDA] * a[i + kk * LDA];
        double* a21 = a + n1;
        double* a22 = a12 + n1;
        for (int j = 0; j < n2; ++j)  // DGEMM: A22 := A22 - A21 A12 (alpha -1, beta 1)
            for (int l = 0; l < n1; ++l) {
                const double t = -1.0 * a12[l + j * LDA];
                for (int i = 0; i < M - n1; ++i) a22[i + j * LDA] = a22[i + j * LDA] + t * a21[i + l * LDA];
            }
        if (!Factor<LDA, M - n1, n2>::run(a22, ipiv + n1)) return false;
        for (int i = n1; i < k; ++i) ipiv[i] += n1;
        for (int i = n1; i < k; ++i)  // DLASWP on A21's columns
            if (ipiv[i] != i)
                for (int j = 0; j < n1; ++j) {
                    const double t = a[i + j * LDA];
                    a[i + j * LDA] = a[ipiv[i] + j * LDA];
                    a[ipiv[i] + j * LDA] = t;
                }
        return true;
    }
};

template <int LDA, int NC, bool OneColumn>
struct Factor<LDA, 1, NC, true, OneColumn> {  // one row
    static bool run(double* a, int* ipiv) {
        ipiv[0] = 0;
        return a[0] != 0.0;
    }
};

template <int LDA, int M>
struct Factor<LDA, M, 1, false, true> {  // one column
    static bool run(double* a, int* ipiv) {
        int p = 0;  // IDAMAX: the first largest magnitude
        double big = a[0] < 0 ? -a[0] : a[0];
        for (int i = 1; i < M; ++i) {
            const double v = a[i] < 0 ? -a[i] : a[i];
            if (v > big) big = v, p = i;
        }
        ipiv[0] = p;
        if (a[p] == 0.0) return false;
        if (p != 0) {
            const double t = a[0];
            a[0] = a[p];
            a[p] = t;
        }
        const double sfmin = 2.2250738585072014e-308;  // DLAMCH('S'): the smallest normal double
        if ((a[0] < 0 ? -a[0] : a[0]) >= sfmin) {
            const double r = 1.0 / a[0];  // DSCAL by the reciprocal
            for (int i = 1; i < M; ++i) a[i] = r * a[i];
        } else {
            for (int i = 1; i < M; ++i) a[i] = a[i] / a[0];
        }
        return true;
    }
};

template <int N>
bool invertLikeLapack(double* a) {
    static_assert(N >= 2 && N < 64, "LAPACK's unblocked paths, which this mirrors, are taken for N < 64");
    int ipiv[N];
    if (!Factor<N, N, N>::run(a, ipiv)) return false;
    // DGETRI, unblocked. First DTRTRI's check, then DTRTI2: inv(U) in place, column by column.
    for (int j = 0; j < N; ++j)
        if (a[j + j * N] == 0.0) return false;
    for (int j = 0; j < N; ++j) {
        double* x = a + j * N;
        x[j] = 1.0 / x[j];
        const double ajj = -x[j];
        for (int jj = 0; jj < j; ++jj)  // DTRMV, upper, no transpose, non-unit: x := U x
            if (x[jj] != 0.0) {
                const double t = x[jj];
                for (int i = 0; i < jj; ++i) x[i] = x[i] + t * a[i + jj * N];
                x[jj] = x[jj] * a[jj + jj * N];
            }
        for (int i = 0; i < j; ++i) x[i] = ajj * x[i];  // DSCAL
    }
    double work[N];
    for (int j = N - 1; j >= 0; --j) {
        for (int i = j + 1; i < N; ++i) {
            work[i] = a[i + j * N];
            a[i + j * N] = 0.0;
        }
        double* y = a + j * N;
        for (int jj = j + 1; jj < N; ++jj) {  // DGEMV: y := y - A(:, j+1:) work(j+1:)
            const double t = -1.0 * work[jj];
            for (int i = 0; i < N; ++i) y[i] = y[i] + t * a[i + jj * N];
        }
    }
    for (int j = N - 2; j >= 0; --j)  // the column interchanges, last first (DSWAP)
        if (ipiv[j] != j)
            for (int i = 0; i < N; ++i) {
                const double t = a[i + j * N];
                a[i + j * N] = a[i + ipiv[j] * N];
                a[i + ipiv[j] * N] = t;
            }
    return true;
}

namespace detail {
template <int M>
struct Sized {};
template <bool Fits>
struct Dispatch {  // sizes outside LAPACK's unblocked range: LAPACK itself
    template <int M>
    static bool run(double*, Sized<M>) { return false; }
};
template <>
struct Dispatch<true> {
    template <int M>
    static bool run(double* a, Sized<M>) {
        double w[M * M];
        for (int i = 0; i < M * M; ++i) w[i] = a[i];
        if (!invertLikeLapack<M>(w)) return false;  // a untouched: LAPACK reports it as before
        for (int i = 0; i < M * M; ++i) a[i] = w[i];
        return true;
    }
};
}  // namespace detail

/// Simbody's lapackInverse() hook: a (M x M, column-major) replaced by its inverse and true, or
/// left as it was and false (a singular matrix, a size or a scalar type this does not take).
template <int M, class Raw>
bool tryInvertLikeLapack(Raw*) {
    return false;
}
template <int M>
bool tryInvertLikeLapack(double* a) {
    return detail::Dispatch<(M >= 2 && M < 64)>::run(a, detail::Sized<M>());
}

}  // namespace hydroleg_small_lu

#endif
