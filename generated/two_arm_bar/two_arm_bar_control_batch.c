/* coopdyn 0.2.0 generated file: DO NOT EDIT. SIMD lane versions of the task and law kernels of system 'two_arm_bar'.
 * inputs hash 88a8468d94ef606b; `make generate` rebuilds it from derive/ and the system file. */
/* Lane (SIMD) versions of the kernels, printed by derive/simd.py from the same CasADi functions as
 * the scalar file; compiled with the host's vector instructions (coopdyn.build.SIMD_FLAGS). */
#define CD_VECTOR
#include <math.h>
/* ---------------------------------------------------------------------------------------------
 * coopdyn math helpers (template derive/templates/cd_math.h), used instead of libm's sin, cos,
 * fmax and fmin by every generated kernel, scalar (cd_sin, ...) and across SIMD lanes (cd_vsin,
 * ... in the batch files). Both versions do the same IEEE operations in the same order, so a lane
 * of a batch equals the scalar run bit for bit (no fast-math, no FMA contraction: the runtime
 * compiles with -ffp-contract=off). libm's own sin could not be vectorised that way.
 * sin/cos: x = n pi/2 + r with n = nearest integer (Cody-Waite, pi/2 in three parts, the first
 * two exact in 33 bits so n * part is exact for |n| < 2^20, plus a fourth tail term), then Cephes'
 * minimax polynomials on |r| <= pi/4 (within 2 ulp of libm, tested); sin x = x for |x| < 2^-27. |x| > CD_TRIG_MAX, inf and NaN go to libm.
 * ------------------------------------------------------------------------------------------- */
#ifndef CD_MATH_H
#define CD_MATH_H
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
#error "coopdyn's kernels need double arithmetic evaluated in double (SSE2), not in x87 extended precision"
#endif

#define CD_TRIG_MAX 1.0e5
#define CD_2_PI 6.36619772367581382433e-01
#define CD_MAGIC 6755399441055744.0 /* 1.5 * 2^52: x + CD_MAGIC - CD_MAGIC rounds x to an integer */
#define CD_PIO2_1 1.57079632673412561417e+00
#define CD_PIO2_2 6.07710050630396597660e-11
#define CD_PIO2_3 2.02226624871116645580e-21
#define CD_PIO2_3T 8.47842766036889956997e-32
#define CD_TINY 7.450580596923828125e-9 /* 2^-27: sin x rounds to x below it (keeps -0) */
#define CD_S0 1.58962301576546568060e-10
#define CD_S1 -2.50507477628578072866e-8
#define CD_S2 2.75573136213857245213e-6
#define CD_S3 -1.98412698295895385996e-4
#define CD_S4 8.33333333332211858878e-3
#define CD_S5 -1.66666666666666307295e-1
#define CD_C0 -1.13585365213876817300e-11
#define CD_C1 2.08757008419747316778e-9
#define CD_C2 -2.75573141792967388112e-7
#define CD_C3 2.48015872888517045348e-5
#define CD_C4 -1.38888888888730564116e-3
#define CD_C5 4.16666666666665929218e-2

/* r = x - n pi/2, its square z, the quadrant n mod 4; then sin r and cos r */
static inline void cd_reduce(double x, double* r, double* z, long long* q)
{
  double nb = x * CD_2_PI + CD_MAGIC, n = nb - CD_MAGIC, rr;
  uint64_t bits;
  memcpy(&bits, &nb, sizeof bits);
  *q = (long long)(bits & 3u);
  rr = x - n * CD_PIO2_1;
  rr = rr - n * CD_PIO2_2;
  rr = rr - n * CD_PIO2_3;
  rr = rr - n * CD_PIO2_3T;
  *r = rr;
  *z = rr * rr;
}

static inline double cd_sin_r(double r, double z)
{
  return r + r * z * (((((CD_S0 * z + CD_S1) * z + CD_S2) * z + CD_S3) * z + CD_S4) * z + CD_S5);
}

static inline double cd_cos_r(double z)
{
  return 1.0 - 0.5 * z + z * z * (((((CD_C0 * z + CD_C1) * z + CD_C2) * z + CD_C3) * z + CD_C4) * z + CD_C5);
}

static inline double cd_sin(double x)
{
  double r, z, v;
  long long q;
  if (!(fabs(x) <= CD_TRIG_MAX)) return sin(x);
  cd_reduce(x, &r, &z, &q);
  v = (q & 1) ? cd_cos_r(z) : cd_sin_r(r, z);
  v = (q & 2) ? -v : v;
  return fabs(x) < CD_TINY ? x : v;
}

static inline double cd_cos(double x)
{
  double r, z, v;
  long long q;
  if (!(fabs(x) <= CD_TRIG_MAX)) return cos(x);
  cd_reduce(x, &r, &z, &q);
  v = (q & 1) ? cd_sin_r(r, z) : cd_cos_r(z);
  return ((q + 1) & 2) ? -v : v;
}

/* x86's maxsd semantics with C99's NaN rule: the larger; the other one if either is NaN. */
static inline double cd_fmax(double x, double y) { return (x > y || y != y) ? x : y; }
static inline double cd_fmin(double x, double y) { return (x < y || y != y) ? x : y; }

#ifdef CD_VECTOR
/* ---- the same across CD_LANES members: GCC/Clang vector extensions, lane l = member l ---- */
#ifndef CD_LANES
#if defined(__AVX512F__)
#define CD_LANES 8
#else
#define CD_LANES 4
#endif
#endif
typedef double cdv __attribute__((vector_size(8 * CD_LANES)));
typedef long long cdl __attribute__((vector_size(8 * CD_LANES)));

static inline cdv cd_splat(double x)
{
  cdv v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = x;
  return v;
}
static inline cdl cd_lsplat(long long x)
{
  cdl v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = x;
  return v;
}
/* m: lane masks (-1 true, 0 false) from a vector comparison */
static inline cdv cd_sel(cdl m, cdv a, cdv b) { return (cdv)((m & (cdl)a) | (~m & (cdl)b)); }
static inline cdv cd_b2d(cdl m) { return (cdv)(m & (cdl)cd_splat(1.0)); }            /* 1.0 / 0.0 */
static inline cdv cd_vif0(cdv c, cdv x) { return (cdv)((c != cd_splat(0.0)) & (cdl)x); } /* c ? x : 0 */
static inline cdv cd_vfabs(cdv x) { return (cdv)((cdl)x & cd_lsplat(0x7fffffffffffffffLL)); }
static inline cdv cd_vfmax(cdv x, cdv y) { return cd_sel((x > y) | (y != y), x, y); }
static inline cdv cd_vfmin(cdv x, cdv y) { return cd_sel((x < y) | (y != y), x, y); }
static inline cdv cd_vsqrt(cdv x)
{
  cdv v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = sqrt(x[l]);  /* vectorised: -fno-math-errno */
  return v;
}
static inline cdv cd_vfloor(cdv x)
{
  cdv v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = floor(x[l]);
  return v;
}
static inline cdv cd_vatan2(cdv y, cdv x)
{
  cdv v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = atan2(y[l], x[l]);
  return v;
}

static inline cdv cd_vsin_r(cdv r, cdv z)
{
  return r + r * z * (((((cd_splat(CD_S0) * z + cd_splat(CD_S1)) * z + cd_splat(CD_S2)) * z + cd_splat(CD_S3)) * z
                       + cd_splat(CD_S4)) * z + cd_splat(CD_S5));
}
static inline cdv cd_vcos_r(cdv z)
{
  return cd_splat(1.0) - cd_splat(0.5) * z + z * z * (((((cd_splat(CD_C0) * z + cd_splat(CD_C1)) * z
         + cd_splat(CD_C2)) * z + cd_splat(CD_C3)) * z + cd_splat(CD_C4)) * z + cd_splat(CD_C5));
}

/* which = 0 sin, 1 cos */
static inline cdv cd_vtrig(cdv x, int which)
{
  cdv nb = x * cd_splat(CD_2_PI) + cd_splat(CD_MAGIC), n = nb - cd_splat(CD_MAGIC), r, z, s, c, v;
  cdl q = (cdl)nb & cd_lsplat(3), big = ~(cd_vfabs(x) <= cd_splat(CD_TRIG_MAX));
  int l, any = 0;
  r = x - n * cd_splat(CD_PIO2_1);
  r = r - n * cd_splat(CD_PIO2_2);
  r = r - n * cd_splat(CD_PIO2_3);
  r = r - n * cd_splat(CD_PIO2_3T);
  z = r * r;
  s = cd_vsin_r(r, z);
  c = cd_vcos_r(z);
  if (which == 0) {
    v = cd_sel((q & cd_lsplat(1)) != cd_lsplat(0), c, s);
    v = cd_sel((q & cd_lsplat(2)) != cd_lsplat(0), -v, v);
    v = cd_sel(cd_vfabs(x) < cd_splat(CD_TINY), x, v);
  } else {
    v = cd_sel((q & cd_lsplat(1)) != cd_lsplat(0), s, c);
    v = cd_sel(((q + cd_lsplat(1)) & cd_lsplat(2)) != cd_lsplat(0), -v, v);
  }
  for (l = 0; l < CD_LANES; ++l) any |= big[l] != 0;
  if (any)
    for (l = 0; l < CD_LANES; ++l)
      if (big[l]) v[l] = which == 0 ? sin(x[l]) : cos(x[l]);
  return v;
}
static inline cdv cd_vsin(cdv x) { return cd_vtrig(x, 0); }
static inline cdv cd_vcos(cdv x) { return cd_vtrig(x, 1); }
#endif /* CD_VECTOR */
#endif /* CD_MATH_H */
#define casadi_real double
#define casadi_int long long int
#ifndef CASADI_SYMBOL_EXPORT
#if defined(__GNUC__)
#define CASADI_SYMBOL_EXPORT __attribute__((visibility("default")))
#else
#define CASADI_SYMBOL_EXPORT
#endif
#endif

void two_arm_bar_path_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24;
  a0 = arg[1][0];
  a1 = arg[1][3];
  a2 = arg[0][0];
  a3 = arg[1][5];
  a2 = a2 - a3;
  a3 = arg[1][6];
  a2 = a2 / a3;
  a4 = cd_splat(0.0);
  a5 = cd_vfmax(a2, a4);
  a6 = cd_splat(1.0);
  a7 = cd_vfmin(a5, a6);
  a8 = a7 * a7;
  a9 = a7 * a8;
  a10 = cd_splat(10.0);
  a11 = cd_splat(15.0);
  a12 = a11 * a7;
  a10 = a10 - a12;
  a12 = cd_splat(6.0);
  a13 = a12 * a8;
  a10 = a10 + a13;
  a13 = a9 * a10;
  a14 = a1 * a13;
  a0 = a0 + a14;
  res[0][0] = a0;
  a0 = arg[1][1];
  a14 = arg[1][4];
  a15 = cd_splat(6.283185307179586);
  a16 = a15 * a13;
  a17 = cd_vsin(a16);
  a18 = a17 / a15;
  a13 = a13 - a18;
  a13 = a14 * a13;
  a0 = a0 + a13;
  res[0][1] = a0;
  a0 = arg[1][2];
  a13 = cd_b2d(a1 != a4);
  a16 = cd_vcos(a16);
  a18 = a6 - a16;
  a18 = a14 * a18;
  a19 = cd_vatan2(a18, a1);
  a19 = cd_vif0(a13, a19);
  a0 = a0 + a19;
  res[0][2] = a0;
  a0 = cd_b2d(a5 <= a6);
  a6 = cd_b2d(a6 <= a5);
  a6 = a0 + a6;
  a0 = a0 / a6;
  a6 = cd_b2d(a4 <= a2);
  a2 = cd_b2d(a2 <= a4);
  a2 = a6 + a2;
  a6 = a6 / a2;
  a6 = a6 / a3;
  a0 = a0 * a6;
  a8 = a8 * a0;
  a6 = cd_splat(2.0) * a7;
  a6 = a6 * a0;
  a3 = a7 * a6;
  a8 = a8 + a3;
  a3 = a10 * a8;
  a2 = a12 * a6;
  a11 = a11 * a0;
  a2 = a2 - a11;
  a11 = a9 * a2;
  a3 = a3 + a11;
  a11 = a1 * a3;
  res[1][0] = a11;
  a11 = cd_splat(0.15915494309189535);
  a4 = a15 * a3;
  a5 = a16 * a4;
  a19 = a11 * a5;
  a3 = a3 - a19;
  a3 = a14 * a3;
  res[1][1] = a3;
  a3 = a18 * a18;
  a19 = a1 * a1;
  a3 = a3 + a19;
  a19 = a1 / a3;
  a20 = a17 * a4;
  a21 = a14 * a20;
  a22 = a19 * a21;
  a22 = cd_vif0(a13, a22);
  res[1][2] = a22;
  a22 = a8 * a2;
  a23 = a0 * a6;
  a6 = a6 * a0;
  a24 = cd_splat(2.0) * a0;
  a0 = a0 * a24;
  a7 = a7 * a0;
  a6 = a6 + a7;
  a23 = a23 + a6;
  a10 = a10 * a23;
  a22 = a22 + a10;
  a2 = a2 * a8;
  a12 = a12 * a0;
  a9 = a9 * a12;
  a2 = a2 + a9;
  a22 = a22 + a2;
  a1 = a1 * a22;
  res[2][0] = a1;
  a15 = a15 * a22;
  a16 = a16 * a15;
  a20 = a4 * a20;
  a16 = a16 - a20;
  a11 = a11 * a16;
  a22 = a22 - a11;
  a22 = a14 * a22;
  res[2][1] = a22;
  a4 = a4 * a5;
  a17 = a17 * a15;
  a4 = a4 + a17;
  a14 = a14 * a4;
  a14 = a19 * a14;
  a19 = a19 / a3;
  a18 = cd_splat(2.0) * a18;
  a18 = a18 * a21;
  a19 = a19 * a18;
  a21 = a21 * a19;
  a14 = a14 - a21;
  a13 = cd_vif0(a13, a14);
  res[2][2] = a13;
}
void two_arm_bar_wall_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13;
  a0 = cd_splat(0.0);
  a1 = arg[2][0];
  a2 = arg[0][0];
  a3 = arg[0][2];
  a4 = cd_vcos(a3);
  a5 = arg[2][4];
  a6 = a4 * a5;
  a3 = cd_vsin(a3);
  a7 = arg[2][5];
  a8 = a3 * a7;
  a6 = a6 - a8;
  a2 = a2 + a6;
  a8 = arg[2][2];
  a8 = a2 - a8;
  a8 = a1 * a8;
  a9 = arg[2][1];
  a10 = arg[0][1];
  a3 = a3 * a5;
  a4 = a4 * a7;
  a3 = a3 + a4;
  a10 = a10 + a3;
  a4 = arg[2][3];
  a4 = a10 - a4;
  a4 = a9 * a4;
  a8 = a8 + a4;
  a4 = -a8;
  a7 = cd_b2d(a0 < a4);
  a5 = arg[2][6];
  a5 = a5 * a8;
  a8 = arg[2][7];
  a11 = arg[1][0];
  a12 = arg[1][2];
  a13 = a12 * a3;
  a11 = a11 - a13;
  a11 = a1 * a11;
  a13 = arg[1][1];
  a12 = a12 * a6;
  a13 = a13 + a12;
  a13 = a9 * a13;
  a11 = a11 + a13;
  a8 = a8 * a11;
  a5 = a5 + a8;
  a5 = -a5;
  a0 = cd_vfmax(a0, a5);
  a1 = a0 * a1;
  a5 = cd_vif0(a7, a1);
  res[0][0] = a5;
  a0 = a0 * a9;
  a9 = cd_vif0(a7, a0);
  res[0][1] = a9;
  res[1][0] = a5;
  res[1][1] = a9;
  a6 = a6 * a0;
  a6 = cd_vif0(a7, a6);
  a3 = a3 * a1;
  a7 = cd_vif0(a7, a3);
  a6 = a6 - a7;
  res[1][2] = a6;
  res[2][0] = a2;
  res[2][1] = a10;
  res[3][0] = a4;
}
