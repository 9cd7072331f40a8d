/* coopdyn generated file: DO NOT EDIT. SIMD batch loops of system 'three_arm', grasps FFF.
 * inputs hash 21a26f6cbf61b868; `make generate` rebuilds it from derive/ and the system file. */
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

static void three_arm_FFF_state_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3;
  a0 = arg[0][3];
  res[0][0] = a0;
  a0 = arg[0][4];
  res[0][1] = a0;
  a1 = arg[0][5];
  res[0][2] = a1;
  a1 = arg[0][6];
  res[0][3] = a1;
  a2 = arg[0][7];
  res[0][4] = a2;
  a2 = arg[0][8];
  res[0][5] = a2;
  a3 = arg[0][0];
  res[0][6] = a3;
  a3 = arg[0][1];
  res[0][7] = a3;
  a3 = arg[0][2];
  res[0][8] = a3;
  a3 = arg[0][12];
  res[1][0] = a3;
  a3 = arg[0][13];
  res[1][1] = a3;
  a3 = arg[0][14];
  res[1][2] = a3;
  a3 = arg[0][15];
  res[1][3] = a3;
  a3 = arg[0][16];
  res[1][4] = a3;
  a3 = arg[0][17];
  res[1][5] = a3;
  a3 = arg[0][9];
  res[1][6] = a3;
  a3 = arg[0][10];
  res[1][7] = a3;
  a3 = arg[0][11];
  res[1][8] = a3;
  a0 = cd_vsin(a0);
  res[2][0] = a0;
  a1 = cd_vsin(a1);
  res[2][1] = a1;
  a2 = cd_vsin(a2);
  res[2][2] = a2;
}
static void three_arm_FFF_cstep_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82, a83, a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  cdv a96, a97, a98, a99, a100, a101, a102, a103, a104, a105, a106, a107, a108, a109, a110, a111;
  cdv a112, a113, a114, a115, a116, a117, a118, a119, a120, a121, a122, a123, a124, a125, a126, a127;
  cdv a128, a129, a130, a131, a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  cdv a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155, a156, a157, a158, a159;
  cdv a160, a161, a162, a163, a164, a165, a166, a167, a168, a169, a170, a171, a172, a173, a174, a175;
  cdv a176, a177, a178, a179, a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  cdv a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203, a204, a205, a206, a207;
  cdv a208, a209, a210, a211, a212, a213, a214, a215, a216, a217, a218, a219, a220, a221, a222, a223;
  cdv a224, a225, a226, a227, a228, a229, a230, a231, a232, a233, a234, a235, a236, a237, a238;
  a0 = arg[0][0];
  a1 = arg[5][0];
  a2 = cd_splat(6.0);
  a2 = a1 / a2;
  a3 = arg[0][9];
  a4 = cd_splat(2.0);
  a4 = a1 / a4;
  a5 = arg[2][0];
  a6 = cd_splat(0.0);
  a7 = arg[4][0];
  a8 = arg[0][2];
  a9 = cd_vcos(a8);
  a10 = arg[4][4];
  a11 = a9 * a10;
  a12 = cd_vsin(a8);
  a13 = arg[4][5];
  a14 = a12 * a13;
  a11 = a11 - a14;
  a14 = a0 + a11;
  a15 = arg[4][2];
  a14 = a14 - a15;
  a14 = a7 * a14;
  a16 = arg[4][1];
  a17 = arg[0][1];
  a18 = a12 * a10;
  a19 = a9 * a13;
  a18 = a18 + a19;
  a19 = a17 + a18;
  a20 = arg[4][3];
  a19 = a19 - a20;
  a19 = a16 * a19;
  a14 = a14 + a19;
  a19 = -a14;
  a19 = cd_b2d(a6 < a19);
  a21 = arg[4][6];
  a14 = a21 * a14;
  a22 = arg[4][7];
  a23 = arg[0][11];
  a24 = a23 * a18;
  a24 = a3 - a24;
  a24 = a7 * a24;
  a25 = arg[0][10];
  a26 = a23 * a11;
  a26 = a25 + a26;
  a26 = a16 * a26;
  a24 = a24 + a26;
  a24 = a22 * a24;
  a14 = a14 + a24;
  a14 = -a14;
  a14 = cd_vfmax(a6, a14);
  a24 = a14 * a7;
  a26 = cd_vif0(a19, a24);
  a26 = a5 + a26;
  a27 = arg[3][51];
  a28 = arg[3][53];
  a29 = a27 * a28;
  a26 = a26 + a29;
  a30 = arg[3][14];
  a31 = arg[3][0];
  a32 = arg[0][3];
  a33 = cd_vcos(a32);
  a34 = arg[3][2];
  a35 = a33 * a34;
  a36 = arg[0][4];
  a37 = a32 + a36;
  a38 = cd_vcos(a37);
  a39 = arg[3][3];
  a40 = a38 * a39;
  a41 = a35 + a40;
  a42 = a31 + a41;
  a43 = arg[3][12];
  a44 = a9 * a43;
  a45 = arg[3][13];
  a46 = a12 * a45;
  a44 = a44 - a46;
  a46 = a0 + a44;
  a42 = a42 - a46;
  a42 = a30 * a42;
  a46 = arg[3][15];
  a47 = cd_vsin(a32);
  a48 = a34 * a47;
  a37 = cd_vsin(a37);
  a49 = a39 * a37;
  a50 = a48 + a49;
  a51 = arg[0][12];
  a52 = a50 * a51;
  a53 = arg[0][13];
  a54 = a49 * a53;
  a52 = a52 + a54;
  a54 = a12 * a43;
  a55 = a9 * a45;
  a54 = a54 + a55;
  a55 = a23 * a54;
  a55 = a3 - a55;
  a52 = a52 + a55;
  a52 = a46 * a52;
  a42 = a42 - a52;
  a26 = a26 + a42;
  a52 = arg[3][31];
  a55 = arg[3][17];
  a56 = arg[0][5];
  a57 = cd_vcos(a56);
  a58 = arg[3][19];
  a59 = a57 * a58;
  a60 = arg[0][6];
  a61 = a56 + a60;
  a62 = cd_vcos(a61);
  a63 = arg[3][20];
  a64 = a62 * a63;
  a65 = a59 + a64;
  a66 = a55 + a65;
  a67 = arg[3][29];
  a68 = a9 * a67;
  a69 = arg[3][30];
  a70 = a12 * a69;
  a68 = a68 - a70;
  a70 = a0 + a68;
  a66 = a66 - a70;
  a66 = a52 * a66;
  a70 = arg[3][32];
  a71 = cd_vsin(a56);
  a72 = a58 * a71;
  a61 = cd_vsin(a61);
  a73 = a63 * a61;
  a74 = a72 + a73;
  a75 = arg[0][14];
  a76 = a74 * a75;
  a77 = arg[0][15];
  a78 = a73 * a77;
  a76 = a76 + a78;
  a78 = a12 * a67;
  a79 = a9 * a69;
  a78 = a78 + a79;
  a79 = a23 * a78;
  a79 = a3 - a79;
  a76 = a76 + a79;
  a76 = a70 * a76;
  a66 = a66 - a76;
  a26 = a26 + a66;
  a76 = arg[3][48];
  a79 = arg[3][34];
  a80 = arg[0][7];
  a81 = cd_vcos(a80);
  a82 = arg[3][36];
  a83 = a81 * a82;
  a84 = arg[0][8];
  a85 = a80 + a84;
  a86 = cd_vcos(a85);
  a87 = arg[3][37];
  a88 = a86 * a87;
  a89 = a83 + a88;
  a90 = a79 + a89;
  a91 = arg[3][46];
  a92 = a9 * a91;
  a93 = arg[3][47];
  a94 = a12 * a93;
  a92 = a92 - a94;
  a94 = a0 + a92;
  a90 = a90 - a94;
  a90 = a76 * a90;
  a94 = arg[3][49];
  a95 = cd_vsin(a80);
  a96 = a82 * a95;
  a85 = cd_vsin(a85);
  a97 = a87 * a85;
  a98 = a96 + a97;
  a99 = arg[0][16];
  a100 = a98 * a99;
  a101 = arg[0][17];
  a102 = a97 * a101;
  a100 = a100 + a102;
  a12 = a12 * a91;
  a9 = a9 * a93;
  a12 = a12 + a9;
  a9 = a23 * a12;
  a9 = a3 - a9;
  a100 = a100 + a9;
  a100 = a94 * a100;
  a90 = a90 - a100;
  a26 = a26 + a90;
  a26 = a26 / a27;
  a100 = a4 * a26;
  a100 = a3 + a100;
  a9 = cd_splat(2.0) * a100;
  a9 = a3 + a9;
  a102 = a4 * a3;
  a102 = a0 + a102;
  a103 = a4 * a23;
  a103 = a8 + a103;
  a104 = cd_vcos(a103);
  a105 = a104 * a10;
  a103 = cd_vsin(a103);
  a106 = a103 * a13;
  a105 = a105 - a106;
  a106 = a102 + a105;
  a106 = a106 - a15;
  a106 = a7 * a106;
  a107 = a4 * a25;
  a107 = a17 + a107;
  a108 = a103 * a10;
  a109 = a104 * a13;
  a108 = a108 + a109;
  a109 = a107 + a108;
  a109 = a109 - a20;
  a109 = a16 * a109;
  a106 = a106 + a109;
  a109 = -a106;
  a109 = cd_b2d(a6 < a109);
  a106 = a21 * a106;
  a110 = arg[2][2];
  a14 = a14 * a16;
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a18 = cd_vif0(a19, a18);
  a11 = a11 - a18;
  a11 = a110 + a11;
  a18 = arg[3][1];
  a24 = a18 + a50;
  a111 = a17 + a54;
  a24 = a24 - a111;
  a24 = a30 * a24;
  a111 = a41 * a51;
  a112 = a40 * a53;
  a111 = a111 + a112;
  a112 = a23 * a44;
  a112 = a25 + a112;
  a111 = a111 - a112;
  a111 = a46 * a111;
  a24 = a24 + a111;
  a44 = a44 * a24;
  a54 = a54 * a42;
  a44 = a44 - a54;
  a11 = a11 + a44;
  a44 = arg[3][18];
  a54 = a44 + a74;
  a111 = a17 + a78;
  a54 = a54 - a111;
  a54 = a52 * a54;
  a111 = a65 * a75;
  a112 = a64 * a77;
  a111 = a111 + a112;
  a112 = a23 * a68;
  a112 = a25 + a112;
  a111 = a111 - a112;
  a111 = a70 * a111;
  a54 = a54 + a111;
  a68 = a68 * a54;
  a78 = a78 * a66;
  a68 = a68 - a78;
  a11 = a11 + a68;
  a68 = arg[3][35];
  a78 = a68 + a98;
  a111 = a17 + a12;
  a78 = a78 - a111;
  a78 = a76 * a78;
  a111 = a89 * a99;
  a112 = a88 * a101;
  a111 = a111 + a112;
  a112 = a23 * a92;
  a112 = a25 + a112;
  a111 = a111 - a112;
  a111 = a94 * a111;
  a78 = a78 + a111;
  a92 = a92 * a78;
  a12 = a12 * a90;
  a92 = a92 - a12;
  a11 = a11 + a92;
  a92 = arg[3][52];
  a11 = a11 / a92;
  a12 = a4 * a11;
  a12 = a23 + a12;
  a111 = a12 * a108;
  a111 = a100 - a111;
  a111 = a7 * a111;
  a112 = arg[2][1];
  a19 = cd_vif0(a19, a14);
  a19 = a112 + a19;
  a14 = arg[3][54];
  a113 = a27 * a14;
  a19 = a19 + a113;
  a19 = a19 + a24;
  a19 = a19 + a54;
  a19 = a19 + a78;
  a19 = a19 / a27;
  a114 = a4 * a19;
  a114 = a25 + a114;
  a115 = a12 * a105;
  a115 = a114 + a115;
  a115 = a16 * a115;
  a111 = a111 + a115;
  a111 = a22 * a111;
  a106 = a106 + a111;
  a106 = -a106;
  a106 = cd_vfmax(a6, a106);
  a111 = a106 * a7;
  a115 = cd_vif0(a109, a111);
  a115 = a5 + a115;
  a115 = a115 + a29;
  a116 = a4 * a51;
  a116 = a32 + a116;
  a117 = cd_vcos(a116);
  a118 = a117 * a34;
  a119 = a4 * a53;
  a119 = a36 + a119;
  a119 = a116 + a119;
  a120 = cd_vcos(a119);
  a121 = a120 * a39;
  a122 = a118 + a121;
  a123 = a31 + a122;
  a124 = a104 * a43;
  a125 = a103 * a45;
  a124 = a124 - a125;
  a125 = a102 + a124;
  a123 = a123 - a125;
  a123 = a30 * a123;
  a116 = cd_vsin(a116);
  a125 = a34 * a116;
  a119 = cd_vsin(a119);
  a126 = a39 * a119;
  a127 = a125 + a126;
  a128 = arg[3][7];
  a129 = arg[3][10];
  a130 = a129 * a129;
  a131 = a38 * a38;
  a132 = arg[3][5];
  a131 = a131 * a132;
  a133 = a130 * a131;
  a133 = a128 + a133;
  a134 = arg[3][11];
  a135 = a134 * a134;
  a131 = a131 * a135;
  a133 = a133 + a131;
  a131 = a37 * a37;
  a131 = a132 * a131;
  a136 = a130 * a131;
  a133 = a133 + a136;
  a131 = a135 * a131;
  a133 = a133 + a131;
  a131 = arg[3][6];
  a136 = arg[3][8];
  a137 = a136 * a136;
  a138 = arg[3][4];
  a139 = a33 * a33;
  a140 = a138 * a139;
  a141 = a137 * a140;
  a141 = a131 + a141;
  a142 = arg[3][9];
  a143 = a142 * a142;
  a140 = a140 * a143;
  a141 = a141 + a140;
  a140 = a47 * a47;
  a144 = a138 * a140;
  a145 = a137 * a144;
  a141 = a141 + a145;
  a144 = a143 * a144;
  a141 = a141 + a144;
  a144 = a34 * a34;
  a144 = a144 * a132;
  a139 = a139 * a144;
  a141 = a141 + a139;
  a140 = a140 * a144;
  a141 = a141 + a140;
  a140 = a132 * a37;
  a139 = a134 * a140;
  a145 = a35 * a139;
  a146 = cd_splat(2.0) * a145;
  a141 = a141 - a146;
  a146 = a38 * a132;
  a147 = a129 * a146;
  a148 = a35 * a147;
  a149 = cd_splat(2.0) * a148;
  a141 = a141 + a149;
  a146 = a134 * a146;
  a149 = a48 * a146;
  a150 = cd_splat(2.0) * a149;
  a141 = a141 + a150;
  a140 = a129 * a140;
  a150 = a48 * a140;
  a151 = cd_splat(2.0) * a150;
  a141 = a141 + a151;
  a141 = a141 + a133;
  a151 = a141 * a133;
  a148 = a148 - a145;
  a148 = a148 + a149;
  a148 = a148 + a150;
  a148 = a148 + a133;
  a150 = a148 * a148;
  a151 = a151 - a150;
  a133 = a133 / a151;
  a150 = arg[1][0];
  a149 = a33 * a142;
  a149 = a149 * a28;
  a149 = a149 * a138;
  a145 = a14 * a138;
  a145 = a136 * a145;
  a33 = a33 * a145;
  a149 = a149 - a33;
  a33 = cd_splat(2.0) * a38;
  a33 = a33 * a129;
  a33 = a33 * a34;
  a33 = a33 * a132;
  a33 = a33 * a47;
  a33 = a33 * a51;
  a33 = a33 * a53;
  a149 = a149 + a33;
  a33 = a38 * a129;
  a33 = a33 * a34;
  a33 = a33 * a132;
  a33 = a33 * a47;
  a152 = a53 * a53;
  a33 = a33 * a152;
  a149 = a149 + a33;
  a33 = a38 * a134;
  a153 = a33 * a28;
  a153 = a153 * a132;
  a149 = a149 + a153;
  a136 = a136 * a28;
  a136 = a136 * a138;
  a153 = a136 * a47;
  a149 = a149 + a153;
  a153 = a142 * a14;
  a153 = a153 * a138;
  a154 = a153 * a47;
  a149 = a149 + a154;
  a154 = a129 * a28;
  a154 = a154 * a132;
  a155 = a154 * a37;
  a149 = a149 + a155;
  a155 = a134 * a14;
  a155 = a155 * a132;
  a156 = a155 * a37;
  a149 = a149 + a156;
  a156 = a28 * a34;
  a156 = a156 * a132;
  a47 = a156 * a47;
  a149 = a149 + a47;
  a47 = a14 * a132;
  a157 = a35 * a47;
  a149 = a149 - a157;
  a157 = a51 * a53;
  a157 = cd_splat(2.0) * a157;
  a158 = a157 * a139;
  a158 = a158 * a48;
  a149 = a149 - a158;
  a158 = a139 * a48;
  a158 = a158 * a152;
  a149 = a149 - a158;
  a152 = a35 * a152;
  a158 = a146 * a152;
  a149 = a149 - a158;
  a157 = a35 * a157;
  a158 = a146 * a157;
  a149 = a149 - a158;
  a152 = a140 * a152;
  a149 = a149 - a152;
  a157 = a140 * a157;
  a149 = a149 - a157;
  a157 = a129 * a47;
  a38 = a38 * a157;
  a149 = a149 - a38;
  a149 = a150 - a149;
  a41 = a41 * a24;
  a50 = a50 * a42;
  a41 = a41 - a50;
  a149 = a149 - a41;
  a133 = a133 * a149;
  a148 = a148 / a151;
  a41 = arg[1][1];
  a50 = a28 * a132;
  a33 = a33 * a50;
  a152 = a129 * a50;
  a158 = a37 * a152;
  a33 = a33 + a158;
  a158 = a134 * a47;
  a37 = a37 * a158;
  a33 = a33 + a37;
  a37 = a51 * a51;
  a48 = a48 * a37;
  a139 = a48 * a139;
  a33 = a33 + a139;
  a48 = a48 * a147;
  a33 = a33 - a48;
  a35 = a35 * a37;
  a146 = a146 * a35;
  a33 = a33 + a146;
  a140 = a140 * a35;
  a33 = a33 + a140;
  a33 = a33 - a38;
  a33 = a41 - a33;
  a40 = a40 * a24;
  a49 = a49 * a42;
  a40 = a40 - a49;
  a33 = a33 - a40;
  a40 = a148 * a33;
  a133 = a133 - a40;
  a40 = a4 * a133;
  a40 = a51 + a40;
  a49 = a127 * a40;
  a141 = a141 / a151;
  a141 = a141 * a33;
  a148 = a148 * a149;
  a141 = a141 - a148;
  a148 = a4 * a141;
  a148 = a53 + a148;
  a149 = a126 * a148;
  a49 = a49 + a149;
  a149 = a103 * a43;
  a33 = a104 * a45;
  a149 = a149 + a33;
  a33 = a12 * a149;
  a33 = a100 - a33;
  a49 = a49 + a33;
  a49 = a46 * a49;
  a123 = a123 - a49;
  a115 = a115 + a123;
  a49 = a4 * a75;
  a49 = a56 + a49;
  a33 = cd_vcos(a49);
  a151 = a33 * a58;
  a42 = a4 * a77;
  a42 = a60 + a42;
  a42 = a49 + a42;
  a24 = cd_vcos(a42);
  a38 = a24 * a63;
  a140 = a151 + a38;
  a35 = a55 + a140;
  a146 = a104 * a67;
  a37 = a103 * a69;
  a146 = a146 - a37;
  a37 = a102 + a146;
  a35 = a35 - a37;
  a35 = a52 * a35;
  a49 = cd_vsin(a49);
  a37 = a58 * a49;
  a42 = cd_vsin(a42);
  a48 = a63 * a42;
  a147 = a37 + a48;
  a139 = arg[3][24];
  a159 = arg[3][27];
  a160 = a159 * a159;
  a161 = a62 * a62;
  a162 = arg[3][22];
  a161 = a161 * a162;
  a163 = a160 * a161;
  a163 = a139 + a163;
  a164 = arg[3][28];
  a165 = a164 * a164;
  a161 = a161 * a165;
  a163 = a163 + a161;
  a161 = a61 * a61;
  a161 = a162 * a161;
  a166 = a160 * a161;
  a163 = a163 + a166;
  a161 = a165 * a161;
  a163 = a163 + a161;
  a161 = arg[3][23];
  a166 = arg[3][25];
  a167 = a166 * a166;
  a168 = arg[3][21];
  a169 = a57 * a57;
  a170 = a168 * a169;
  a171 = a167 * a170;
  a171 = a161 + a171;
  a172 = arg[3][26];
  a173 = a172 * a172;
  a170 = a170 * a173;
  a171 = a171 + a170;
  a170 = a71 * a71;
  a174 = a168 * a170;
  a175 = a167 * a174;
  a171 = a171 + a175;
  a174 = a173 * a174;
  a171 = a171 + a174;
  a174 = a58 * a58;
  a174 = a174 * a162;
  a169 = a169 * a174;
  a171 = a171 + a169;
  a170 = a170 * a174;
  a171 = a171 + a170;
  a170 = a162 * a61;
  a169 = a164 * a170;
  a175 = a59 * a169;
  a176 = cd_splat(2.0) * a175;
  a171 = a171 - a176;
  a176 = a62 * a162;
  a177 = a159 * a176;
  a178 = a59 * a177;
  a179 = cd_splat(2.0) * a178;
  a171 = a171 + a179;
  a176 = a164 * a176;
  a179 = a72 * a176;
  a180 = cd_splat(2.0) * a179;
  a171 = a171 + a180;
  a170 = a159 * a170;
  a180 = a72 * a170;
  a181 = cd_splat(2.0) * a180;
  a171 = a171 + a181;
  a171 = a171 + a163;
  a181 = a171 * a163;
  a178 = a178 - a175;
  a178 = a178 + a179;
  a178 = a178 + a180;
  a178 = a178 + a163;
  a180 = a178 * a178;
  a181 = a181 - a180;
  a163 = a163 / a181;
  a180 = arg[1][2];
  a179 = a57 * a172;
  a179 = a179 * a28;
  a179 = a179 * a168;
  a175 = a14 * a168;
  a175 = a166 * a175;
  a57 = a57 * a175;
  a179 = a179 - a57;
  a57 = cd_splat(2.0) * a62;
  a57 = a57 * a159;
  a57 = a57 * a58;
  a57 = a57 * a162;
  a57 = a57 * a71;
  a57 = a57 * a75;
  a57 = a57 * a77;
  a179 = a179 + a57;
  a57 = a62 * a159;
  a57 = a57 * a58;
  a57 = a57 * a162;
  a57 = a57 * a71;
  a182 = a77 * a77;
  a57 = a57 * a182;
  a179 = a179 + a57;
  a57 = a62 * a164;
  a183 = a57 * a28;
  a183 = a183 * a162;
  a179 = a179 + a183;
  a166 = a166 * a28;
  a166 = a166 * a168;
  a183 = a166 * a71;
  a179 = a179 + a183;
  a183 = a172 * a14;
  a183 = a183 * a168;
  a184 = a183 * a71;
  a179 = a179 + a184;
  a184 = a159 * a28;
  a184 = a184 * a162;
  a185 = a184 * a61;
  a179 = a179 + a185;
  a185 = a164 * a14;
  a185 = a185 * a162;
  a186 = a185 * a61;
  a179 = a179 + a186;
  a186 = a28 * a58;
  a186 = a186 * a162;
  a71 = a186 * a71;
  a179 = a179 + a71;
  a71 = a14 * a162;
  a187 = a59 * a71;
  a179 = a179 - a187;
  a187 = a75 * a77;
  a187 = cd_splat(2.0) * a187;
  a188 = a187 * a169;
  a188 = a188 * a72;
  a179 = a179 - a188;
  a188 = a169 * a72;
  a188 = a188 * a182;
  a179 = a179 - a188;
  a182 = a59 * a182;
  a188 = a176 * a182;
  a179 = a179 - a188;
  a187 = a59 * a187;
  a188 = a176 * a187;
  a179 = a179 - a188;
  a182 = a170 * a182;
  a179 = a179 - a182;
  a187 = a170 * a187;
  a179 = a179 - a187;
  a187 = a159 * a71;
  a62 = a62 * a187;
  a179 = a179 - a62;
  a179 = a180 - a179;
  a65 = a65 * a54;
  a74 = a74 * a66;
  a65 = a65 - a74;
  a179 = a179 - a65;
  a163 = a163 * a179;
  a178 = a178 / a181;
  a65 = arg[1][3];
  a74 = a28 * a162;
  a57 = a57 * a74;
  a182 = a159 * a74;
  a188 = a61 * a182;
  a57 = a57 + a188;
  a188 = a164 * a71;
  a61 = a61 * a188;
  a57 = a57 + a61;
  a61 = a75 * a75;
  a72 = a72 * a61;
  a169 = a72 * a169;
  a57 = a57 + a169;
  a72 = a72 * a177;
  a57 = a57 - a72;
  a59 = a59 * a61;
  a176 = a176 * a59;
  a57 = a57 + a176;
  a170 = a170 * a59;
  a57 = a57 + a170;
  a57 = a57 - a62;
  a57 = a65 - a57;
  a64 = a64 * a54;
  a73 = a73 * a66;
  a64 = a64 - a73;
  a57 = a57 - a64;
  a64 = a178 * a57;
  a163 = a163 - a64;
  a64 = a4 * a163;
  a64 = a75 + a64;
  a73 = a147 * a64;
  a171 = a171 / a181;
  a171 = a171 * a57;
  a178 = a178 * a179;
  a171 = a171 - a178;
  a178 = a4 * a171;
  a178 = a77 + a178;
  a179 = a48 * a178;
  a73 = a73 + a179;
  a179 = a103 * a67;
  a57 = a104 * a69;
  a179 = a179 + a57;
  a57 = a12 * a179;
  a57 = a100 - a57;
  a73 = a73 + a57;
  a73 = a70 * a73;
  a35 = a35 - a73;
  a115 = a115 + a35;
  a73 = a4 * a99;
  a73 = a80 + a73;
  a57 = cd_vcos(a73);
  a181 = a57 * a82;
  a66 = a4 * a101;
  a66 = a84 + a66;
  a66 = a73 + a66;
  a54 = cd_vcos(a66);
  a62 = a54 * a87;
  a170 = a181 + a62;
  a59 = a79 + a170;
  a176 = a104 * a91;
  a61 = a103 * a93;
  a176 = a176 - a61;
  a102 = a102 + a176;
  a59 = a59 - a102;
  a59 = a76 * a59;
  a73 = cd_vsin(a73);
  a102 = a82 * a73;
  a66 = cd_vsin(a66);
  a61 = a87 * a66;
  a72 = a102 + a61;
  a177 = arg[3][41];
  a169 = arg[3][44];
  a189 = a169 * a169;
  a190 = a86 * a86;
  a191 = arg[3][39];
  a190 = a190 * a191;
  a192 = a189 * a190;
  a192 = a177 + a192;
  a193 = arg[3][45];
  a194 = a193 * a193;
  a190 = a190 * a194;
  a192 = a192 + a190;
  a190 = a85 * a85;
  a190 = a191 * a190;
  a195 = a189 * a190;
  a192 = a192 + a195;
  a190 = a194 * a190;
  a192 = a192 + a190;
  a190 = arg[3][40];
  a195 = arg[3][42];
  a196 = a195 * a195;
  a197 = arg[3][38];
  a198 = a81 * a81;
  a199 = a197 * a198;
  a200 = a196 * a199;
  a200 = a190 + a200;
  a201 = arg[3][43];
  a202 = a201 * a201;
  a199 = a199 * a202;
  a200 = a200 + a199;
  a199 = a95 * a95;
  a203 = a197 * a199;
  a204 = a196 * a203;
  a200 = a200 + a204;
  a203 = a202 * a203;
  a200 = a200 + a203;
  a203 = a82 * a82;
  a203 = a203 * a191;
  a198 = a198 * a203;
  a200 = a200 + a198;
  a199 = a199 * a203;
  a200 = a200 + a199;
  a199 = a191 * a85;
  a198 = a193 * a199;
  a204 = a83 * a198;
  a205 = cd_splat(2.0) * a204;
  a200 = a200 - a205;
  a205 = a86 * a191;
  a206 = a169 * a205;
  a207 = a83 * a206;
  a208 = cd_splat(2.0) * a207;
  a200 = a200 + a208;
  a205 = a193 * a205;
  a208 = a96 * a205;
  a209 = cd_splat(2.0) * a208;
  a200 = a200 + a209;
  a199 = a169 * a199;
  a209 = a96 * a199;
  a210 = cd_splat(2.0) * a209;
  a200 = a200 + a210;
  a200 = a200 + a192;
  a210 = a200 * a192;
  a207 = a207 - a204;
  a207 = a207 + a208;
  a207 = a207 + a209;
  a207 = a207 + a192;
  a209 = a207 * a207;
  a210 = a210 - a209;
  a192 = a192 / a210;
  a209 = arg[1][4];
  a208 = a81 * a201;
  a208 = a208 * a28;
  a208 = a208 * a197;
  a204 = a14 * a197;
  a204 = a195 * a204;
  a81 = a81 * a204;
  a208 = a208 - a81;
  a81 = cd_splat(2.0) * a86;
  a81 = a81 * a169;
  a81 = a81 * a82;
  a81 = a81 * a191;
  a81 = a81 * a95;
  a81 = a81 * a99;
  a81 = a81 * a101;
  a208 = a208 + a81;
  a81 = a86 * a169;
  a81 = a81 * a82;
  a81 = a81 * a191;
  a81 = a81 * a95;
  a211 = a101 * a101;
  a81 = a81 * a211;
  a208 = a208 + a81;
  a81 = a86 * a193;
  a212 = a81 * a28;
  a212 = a212 * a191;
  a208 = a208 + a212;
  a195 = a195 * a28;
  a195 = a195 * a197;
  a212 = a195 * a95;
  a208 = a208 + a212;
  a212 = a201 * a14;
  a212 = a212 * a197;
  a213 = a212 * a95;
  a208 = a208 + a213;
  a213 = a169 * a28;
  a213 = a213 * a191;
  a214 = a213 * a85;
  a208 = a208 + a214;
  a214 = a193 * a14;
  a214 = a214 * a191;
  a215 = a214 * a85;
  a208 = a208 + a215;
  a215 = a28 * a82;
  a215 = a215 * a191;
  a95 = a215 * a95;
  a208 = a208 + a95;
  a14 = a14 * a191;
  a95 = a83 * a14;
  a208 = a208 - a95;
  a95 = a99 * a101;
  a95 = cd_splat(2.0) * a95;
  a216 = a95 * a198;
  a216 = a216 * a96;
  a208 = a208 - a216;
  a216 = a198 * a96;
  a216 = a216 * a211;
  a208 = a208 - a216;
  a211 = a83 * a211;
  a216 = a205 * a211;
  a208 = a208 - a216;
  a95 = a83 * a95;
  a216 = a205 * a95;
  a208 = a208 - a216;
  a211 = a199 * a211;
  a208 = a208 - a211;
  a95 = a199 * a95;
  a208 = a208 - a95;
  a95 = a169 * a14;
  a86 = a86 * a95;
  a208 = a208 - a86;
  a208 = a209 - a208;
  a89 = a89 * a78;
  a98 = a98 * a90;
  a89 = a89 - a98;
  a208 = a208 - a89;
  a192 = a192 * a208;
  a207 = a207 / a210;
  a89 = arg[1][5];
  a98 = a28 * a191;
  a81 = a81 * a98;
  a211 = a169 * a98;
  a216 = a85 * a211;
  a81 = a81 + a216;
  a216 = a193 * a14;
  a85 = a85 * a216;
  a81 = a81 + a85;
  a85 = a99 * a99;
  a96 = a96 * a85;
  a198 = a96 * a198;
  a81 = a81 + a198;
  a96 = a96 * a206;
  a81 = a81 - a96;
  a83 = a83 * a85;
  a205 = a205 * a83;
  a81 = a81 + a205;
  a199 = a199 * a83;
  a81 = a81 + a199;
  a81 = a81 - a86;
  a81 = a89 - a81;
  a88 = a88 * a78;
  a97 = a97 * a90;
  a88 = a88 - a97;
  a81 = a81 - a88;
  a88 = a207 * a81;
  a192 = a192 - a88;
  a88 = a4 * a192;
  a88 = a99 + a88;
  a97 = a72 * a88;
  a200 = a200 / a210;
  a200 = a200 * a81;
  a207 = a207 * a208;
  a200 = a200 - a207;
  a207 = a4 * a200;
  a207 = a101 + a207;
  a208 = a61 * a207;
  a97 = a97 + a208;
  a103 = a103 * a91;
  a104 = a104 * a93;
  a103 = a103 + a104;
  a104 = a12 * a103;
  a104 = a100 - a104;
  a97 = a97 + a104;
  a97 = a94 * a97;
  a59 = a59 - a97;
  a115 = a115 + a59;
  a115 = a115 / a27;
  a97 = a4 * a115;
  a97 = a3 + a97;
  a104 = cd_splat(2.0) * a97;
  a9 = a9 + a104;
  a100 = a4 * a100;
  a100 = a0 + a100;
  a104 = a4 * a12;
  a104 = a8 + a104;
  a208 = cd_vcos(a104);
  a81 = a208 * a10;
  a104 = cd_vsin(a104);
  a210 = a104 * a13;
  a81 = a81 - a210;
  a210 = a100 + a81;
  a210 = a210 - a15;
  a210 = a7 * a210;
  a90 = a4 * a114;
  a90 = a17 + a90;
  a78 = a104 * a10;
  a86 = a208 * a13;
  a78 = a78 + a86;
  a86 = a90 + a78;
  a86 = a86 - a20;
  a86 = a16 * a86;
  a210 = a210 + a86;
  a86 = -a210;
  a86 = cd_b2d(a6 < a86);
  a210 = a21 * a210;
  a106 = a106 * a16;
  a105 = a105 * a106;
  a105 = cd_vif0(a109, a105);
  a108 = a108 * a111;
  a108 = cd_vif0(a109, a108);
  a105 = a105 - a108;
  a105 = a110 + a105;
  a108 = a18 + a127;
  a111 = a107 + a149;
  a108 = a108 - a111;
  a108 = a30 * a108;
  a111 = a122 * a40;
  a199 = a121 * a148;
  a111 = a111 + a199;
  a199 = a12 * a124;
  a199 = a114 + a199;
  a111 = a111 - a199;
  a111 = a46 * a111;
  a108 = a108 + a111;
  a124 = a124 * a108;
  a149 = a149 * a123;
  a124 = a124 - a149;
  a105 = a105 + a124;
  a124 = a44 + a147;
  a149 = a107 + a179;
  a124 = a124 - a149;
  a124 = a52 * a124;
  a149 = a140 * a64;
  a111 = a38 * a178;
  a149 = a149 + a111;
  a111 = a12 * a146;
  a111 = a114 + a111;
  a149 = a149 - a111;
  a149 = a70 * a149;
  a124 = a124 + a149;
  a146 = a146 * a124;
  a179 = a179 * a35;
  a146 = a146 - a179;
  a105 = a105 + a146;
  a146 = a68 + a72;
  a107 = a107 + a103;
  a146 = a146 - a107;
  a146 = a76 * a146;
  a107 = a170 * a88;
  a179 = a62 * a207;
  a107 = a107 + a179;
  a179 = a12 * a176;
  a179 = a114 + a179;
  a107 = a107 - a179;
  a107 = a94 * a107;
  a146 = a146 + a107;
  a176 = a176 * a146;
  a103 = a103 * a59;
  a176 = a176 - a103;
  a105 = a105 + a176;
  a105 = a105 / a92;
  a176 = a4 * a105;
  a176 = a23 + a176;
  a103 = a176 * a78;
  a103 = a97 - a103;
  a103 = a7 * a103;
  a109 = cd_vif0(a109, a106);
  a109 = a112 + a109;
  a109 = a109 + a113;
  a109 = a109 + a108;
  a109 = a109 + a124;
  a109 = a109 + a146;
  a109 = a109 / a27;
  a106 = a4 * a109;
  a106 = a25 + a106;
  a107 = a176 * a81;
  a107 = a106 + a107;
  a107 = a16 * a107;
  a103 = a103 + a107;
  a103 = a22 * a103;
  a210 = a210 + a103;
  a210 = -a210;
  a210 = cd_vfmax(a6, a210);
  a103 = a210 * a7;
  a107 = cd_vif0(a86, a103);
  a107 = a5 + a107;
  a107 = a107 + a29;
  a179 = a4 * a40;
  a179 = a32 + a179;
  a149 = cd_vcos(a179);
  a111 = a149 * a34;
  a199 = a4 * a148;
  a199 = a36 + a199;
  a199 = a179 + a199;
  a83 = cd_vcos(a199);
  a205 = a83 * a39;
  a85 = a111 + a205;
  a96 = a31 + a85;
  a206 = a208 * a43;
  a198 = a104 * a45;
  a206 = a206 - a198;
  a198 = a100 + a206;
  a96 = a96 - a198;
  a96 = a30 * a96;
  a179 = cd_vsin(a179);
  a198 = a34 * a179;
  a199 = cd_vsin(a199);
  a217 = a39 * a199;
  a218 = a198 + a217;
  a219 = a120 * a120;
  a219 = a219 * a132;
  a220 = a130 * a219;
  a220 = a128 + a220;
  a219 = a219 * a135;
  a220 = a220 + a219;
  a219 = a119 * a119;
  a219 = a132 * a219;
  a221 = a130 * a219;
  a220 = a220 + a221;
  a219 = a135 * a219;
  a220 = a220 + a219;
  a219 = a117 * a117;
  a221 = a138 * a219;
  a222 = a137 * a221;
  a222 = a131 + a222;
  a221 = a221 * a143;
  a222 = a222 + a221;
  a221 = a116 * a116;
  a223 = a138 * a221;
  a224 = a137 * a223;
  a222 = a222 + a224;
  a223 = a143 * a223;
  a222 = a222 + a223;
  a219 = a219 * a144;
  a222 = a222 + a219;
  a221 = a221 * a144;
  a222 = a222 + a221;
  a221 = a132 * a119;
  a219 = a134 * a221;
  a223 = a118 * a219;
  a224 = cd_splat(2.0) * a223;
  a222 = a222 - a224;
  a224 = a120 * a132;
  a225 = a129 * a224;
  a226 = a118 * a225;
  a227 = cd_splat(2.0) * a226;
  a222 = a222 + a227;
  a224 = a134 * a224;
  a227 = a125 * a224;
  a228 = cd_splat(2.0) * a227;
  a222 = a222 + a228;
  a221 = a129 * a221;
  a228 = a125 * a221;
  a229 = cd_splat(2.0) * a228;
  a222 = a222 + a229;
  a222 = a222 + a220;
  a229 = a222 * a220;
  a226 = a226 - a223;
  a226 = a226 + a227;
  a226 = a226 + a228;
  a226 = a226 + a220;
  a228 = a226 * a226;
  a229 = a229 - a228;
  a220 = a220 / a229;
  a228 = a117 * a142;
  a228 = a228 * a28;
  a228 = a228 * a138;
  a117 = a117 * a145;
  a228 = a228 - a117;
  a117 = cd_splat(2.0) * a120;
  a117 = a117 * a129;
  a117 = a117 * a34;
  a117 = a117 * a132;
  a117 = a117 * a116;
  a117 = a117 * a40;
  a117 = a117 * a148;
  a228 = a228 + a117;
  a117 = a120 * a129;
  a117 = a117 * a34;
  a117 = a117 * a132;
  a117 = a117 * a116;
  a227 = a148 * a148;
  a117 = a117 * a227;
  a228 = a228 + a117;
  a117 = a120 * a134;
  a223 = a117 * a28;
  a223 = a223 * a132;
  a228 = a228 + a223;
  a223 = a136 * a116;
  a228 = a228 + a223;
  a223 = a153 * a116;
  a228 = a228 + a223;
  a223 = a154 * a119;
  a228 = a228 + a223;
  a223 = a155 * a119;
  a228 = a228 + a223;
  a116 = a156 * a116;
  a228 = a228 + a116;
  a116 = a118 * a47;
  a228 = a228 - a116;
  a116 = a40 * a148;
  a116 = cd_splat(2.0) * a116;
  a223 = a116 * a219;
  a223 = a223 * a125;
  a228 = a228 - a223;
  a223 = a219 * a125;
  a223 = a223 * a227;
  a228 = a228 - a223;
  a227 = a118 * a227;
  a223 = a224 * a227;
  a228 = a228 - a223;
  a116 = a118 * a116;
  a223 = a224 * a116;
  a228 = a228 - a223;
  a227 = a221 * a227;
  a228 = a228 - a227;
  a116 = a221 * a116;
  a228 = a228 - a116;
  a120 = a120 * a157;
  a228 = a228 - a120;
  a228 = a150 - a228;
  a122 = a122 * a108;
  a127 = a127 * a123;
  a122 = a122 - a127;
  a228 = a228 - a122;
  a220 = a220 * a228;
  a226 = a226 / a229;
  a117 = a117 * a50;
  a122 = a119 * a152;
  a117 = a117 + a122;
  a119 = a119 * a158;
  a117 = a117 + a119;
  a119 = a40 * a40;
  a125 = a125 * a119;
  a219 = a125 * a219;
  a117 = a117 + a219;
  a125 = a125 * a225;
  a117 = a117 - a125;
  a118 = a118 * a119;
  a224 = a224 * a118;
  a117 = a117 + a224;
  a221 = a221 * a118;
  a117 = a117 + a221;
  a117 = a117 - a120;
  a117 = a41 - a117;
  a121 = a121 * a108;
  a126 = a126 * a123;
  a121 = a121 - a126;
  a117 = a117 - a121;
  a121 = a226 * a117;
  a220 = a220 - a121;
  a121 = a4 * a220;
  a121 = a51 + a121;
  a126 = a218 * a121;
  a222 = a222 / a229;
  a222 = a222 * a117;
  a226 = a226 * a228;
  a222 = a222 - a226;
  a226 = a4 * a222;
  a226 = a53 + a226;
  a228 = a217 * a226;
  a126 = a126 + a228;
  a228 = a104 * a43;
  a117 = a208 * a45;
  a228 = a228 + a117;
  a117 = a176 * a228;
  a117 = a97 - a117;
  a126 = a126 + a117;
  a126 = a46 * a126;
  a96 = a96 - a126;
  a107 = a107 + a96;
  a126 = a4 * a64;
  a126 = a56 + a126;
  a117 = cd_vcos(a126);
  a229 = a117 * a58;
  a123 = a4 * a178;
  a123 = a60 + a123;
  a123 = a126 + a123;
  a108 = cd_vcos(a123);
  a120 = a108 * a63;
  a221 = a229 + a120;
  a118 = a55 + a221;
  a224 = a208 * a67;
  a119 = a104 * a69;
  a224 = a224 - a119;
  a119 = a100 + a224;
  a118 = a118 - a119;
  a118 = a52 * a118;
  a126 = cd_vsin(a126);
  a119 = a58 * a126;
  a123 = cd_vsin(a123);
  a125 = a63 * a123;
  a225 = a119 + a125;
  a219 = a24 * a24;
  a219 = a219 * a162;
  a122 = a160 * a219;
  a122 = a139 + a122;
  a219 = a219 * a165;
  a122 = a122 + a219;
  a219 = a42 * a42;
  a219 = a162 * a219;
  a127 = a160 * a219;
  a122 = a122 + a127;
  a219 = a165 * a219;
  a122 = a122 + a219;
  a219 = a33 * a33;
  a127 = a168 * a219;
  a116 = a167 * a127;
  a116 = a161 + a116;
  a127 = a127 * a173;
  a116 = a116 + a127;
  a127 = a49 * a49;
  a227 = a168 * a127;
  a223 = a167 * a227;
  a116 = a116 + a223;
  a227 = a173 * a227;
  a116 = a116 + a227;
  a219 = a219 * a174;
  a116 = a116 + a219;
  a127 = a127 * a174;
  a116 = a116 + a127;
  a127 = a162 * a42;
  a219 = a164 * a127;
  a227 = a151 * a219;
  a223 = cd_splat(2.0) * a227;
  a116 = a116 - a223;
  a223 = a24 * a162;
  a230 = a159 * a223;
  a231 = a151 * a230;
  a232 = cd_splat(2.0) * a231;
  a116 = a116 + a232;
  a223 = a164 * a223;
  a232 = a37 * a223;
  a233 = cd_splat(2.0) * a232;
  a116 = a116 + a233;
  a127 = a159 * a127;
  a233 = a37 * a127;
  a234 = cd_splat(2.0) * a233;
  a116 = a116 + a234;
  a116 = a116 + a122;
  a234 = a116 * a122;
  a231 = a231 - a227;
  a231 = a231 + a232;
  a231 = a231 + a233;
  a231 = a231 + a122;
  a233 = a231 * a231;
  a234 = a234 - a233;
  a122 = a122 / a234;
  a233 = a33 * a172;
  a233 = a233 * a28;
  a233 = a233 * a168;
  a33 = a33 * a175;
  a233 = a233 - a33;
  a33 = cd_splat(2.0) * a24;
  a33 = a33 * a159;
  a33 = a33 * a58;
  a33 = a33 * a162;
  a33 = a33 * a49;
  a33 = a33 * a64;
  a33 = a33 * a178;
  a233 = a233 + a33;
  a33 = a24 * a159;
  a33 = a33 * a58;
  a33 = a33 * a162;
  a33 = a33 * a49;
  a232 = a178 * a178;
  a33 = a33 * a232;
  a233 = a233 + a33;
  a33 = a24 * a164;
  a227 = a33 * a28;
  a227 = a227 * a162;
  a233 = a233 + a227;
  a227 = a166 * a49;
  a233 = a233 + a227;
  a227 = a183 * a49;
  a233 = a233 + a227;
  a227 = a184 * a42;
  a233 = a233 + a227;
  a227 = a185 * a42;
  a233 = a233 + a227;
  a49 = a186 * a49;
  a233 = a233 + a49;
  a49 = a151 * a71;
  a233 = a233 - a49;
  a49 = a64 * a178;
  a49 = cd_splat(2.0) * a49;
  a227 = a49 * a219;
  a227 = a227 * a37;
  a233 = a233 - a227;
  a227 = a219 * a37;
  a227 = a227 * a232;
  a233 = a233 - a227;
  a232 = a151 * a232;
  a227 = a223 * a232;
  a233 = a233 - a227;
  a49 = a151 * a49;
  a227 = a223 * a49;
  a233 = a233 - a227;
  a232 = a127 * a232;
  a233 = a233 - a232;
  a49 = a127 * a49;
  a233 = a233 - a49;
  a24 = a24 * a187;
  a233 = a233 - a24;
  a233 = a180 - a233;
  a140 = a140 * a124;
  a147 = a147 * a35;
  a140 = a140 - a147;
  a233 = a233 - a140;
  a122 = a122 * a233;
  a231 = a231 / a234;
  a33 = a33 * a74;
  a140 = a42 * a182;
  a33 = a33 + a140;
  a42 = a42 * a188;
  a33 = a33 + a42;
  a42 = a64 * a64;
  a37 = a37 * a42;
  a219 = a37 * a219;
  a33 = a33 + a219;
  a37 = a37 * a230;
  a33 = a33 - a37;
  a151 = a151 * a42;
  a223 = a223 * a151;
  a33 = a33 + a223;
  a127 = a127 * a151;
  a33 = a33 + a127;
  a33 = a33 - a24;
  a33 = a65 - a33;
  a38 = a38 * a124;
  a48 = a48 * a35;
  a38 = a38 - a48;
  a33 = a33 - a38;
  a38 = a231 * a33;
  a122 = a122 - a38;
  a38 = a4 * a122;
  a38 = a75 + a38;
  a48 = a225 * a38;
  a116 = a116 / a234;
  a116 = a116 * a33;
  a231 = a231 * a233;
  a116 = a116 - a231;
  a231 = a4 * a116;
  a231 = a77 + a231;
  a233 = a125 * a231;
  a48 = a48 + a233;
  a233 = a104 * a67;
  a33 = a208 * a69;
  a233 = a233 + a33;
  a33 = a176 * a233;
  a33 = a97 - a33;
  a48 = a48 + a33;
  a48 = a70 * a48;
  a118 = a118 - a48;
  a107 = a107 + a118;
  a48 = a4 * a88;
  a48 = a80 + a48;
  a33 = cd_vcos(a48);
  a234 = a33 * a82;
  a35 = a4 * a207;
  a35 = a84 + a35;
  a35 = a48 + a35;
  a124 = cd_vcos(a35);
  a24 = a124 * a87;
  a127 = a234 + a24;
  a151 = a79 + a127;
  a223 = a208 * a91;
  a42 = a104 * a93;
  a223 = a223 - a42;
  a100 = a100 + a223;
  a151 = a151 - a100;
  a151 = a76 * a151;
  a48 = cd_vsin(a48);
  a100 = a82 * a48;
  a35 = cd_vsin(a35);
  a42 = a87 * a35;
  a37 = a100 + a42;
  a230 = a54 * a54;
  a230 = a230 * a191;
  a219 = a189 * a230;
  a219 = a177 + a219;
  a230 = a230 * a194;
  a219 = a219 + a230;
  a230 = a66 * a66;
  a230 = a191 * a230;
  a140 = a189 * a230;
  a219 = a219 + a140;
  a230 = a194 * a230;
  a219 = a219 + a230;
  a230 = a57 * a57;
  a140 = a197 * a230;
  a147 = a196 * a140;
  a147 = a190 + a147;
  a140 = a140 * a202;
  a147 = a147 + a140;
  a140 = a73 * a73;
  a49 = a197 * a140;
  a232 = a196 * a49;
  a147 = a147 + a232;
  a49 = a202 * a49;
  a147 = a147 + a49;
  a230 = a230 * a203;
  a147 = a147 + a230;
  a140 = a140 * a203;
  a147 = a147 + a140;
  a140 = a191 * a66;
  a230 = a193 * a140;
  a49 = a181 * a230;
  a232 = cd_splat(2.0) * a49;
  a147 = a147 - a232;
  a232 = a54 * a191;
  a227 = a169 * a232;
  a235 = a181 * a227;
  a236 = cd_splat(2.0) * a235;
  a147 = a147 + a236;
  a232 = a193 * a232;
  a236 = a102 * a232;
  a237 = cd_splat(2.0) * a236;
  a147 = a147 + a237;
  a140 = a169 * a140;
  a237 = a102 * a140;
  a238 = cd_splat(2.0) * a237;
  a147 = a147 + a238;
  a147 = a147 + a219;
  a238 = a147 * a219;
  a235 = a235 - a49;
  a235 = a235 + a236;
  a235 = a235 + a237;
  a235 = a235 + a219;
  a237 = a235 * a235;
  a238 = a238 - a237;
  a219 = a219 / a238;
  a237 = a57 * a201;
  a237 = a237 * a28;
  a237 = a237 * a197;
  a57 = a57 * a204;
  a237 = a237 - a57;
  a57 = cd_splat(2.0) * a54;
  a57 = a57 * a169;
  a57 = a57 * a82;
  a57 = a57 * a191;
  a57 = a57 * a73;
  a57 = a57 * a88;
  a57 = a57 * a207;
  a237 = a237 + a57;
  a57 = a54 * a169;
  a57 = a57 * a82;
  a57 = a57 * a191;
  a57 = a57 * a73;
  a236 = a207 * a207;
  a57 = a57 * a236;
  a237 = a237 + a57;
  a57 = a54 * a193;
  a49 = a57 * a28;
  a49 = a49 * a191;
  a237 = a237 + a49;
  a49 = a195 * a73;
  a237 = a237 + a49;
  a49 = a212 * a73;
  a237 = a237 + a49;
  a49 = a213 * a66;
  a237 = a237 + a49;
  a49 = a214 * a66;
  a237 = a237 + a49;
  a73 = a215 * a73;
  a237 = a237 + a73;
  a73 = a181 * a14;
  a237 = a237 - a73;
  a73 = a88 * a207;
  a73 = cd_splat(2.0) * a73;
  a49 = a73 * a230;
  a49 = a49 * a102;
  a237 = a237 - a49;
  a49 = a230 * a102;
  a49 = a49 * a236;
  a237 = a237 - a49;
  a236 = a181 * a236;
  a49 = a232 * a236;
  a237 = a237 - a49;
  a73 = a181 * a73;
  a49 = a232 * a73;
  a237 = a237 - a49;
  a236 = a140 * a236;
  a237 = a237 - a236;
  a73 = a140 * a73;
  a237 = a237 - a73;
  a54 = a54 * a95;
  a237 = a237 - a54;
  a237 = a209 - a237;
  a170 = a170 * a146;
  a72 = a72 * a59;
  a170 = a170 - a72;
  a237 = a237 - a170;
  a219 = a219 * a237;
  a235 = a235 / a238;
  a57 = a57 * a98;
  a170 = a66 * a211;
  a57 = a57 + a170;
  a66 = a66 * a216;
  a57 = a57 + a66;
  a66 = a88 * a88;
  a102 = a102 * a66;
  a230 = a102 * a230;
  a57 = a57 + a230;
  a102 = a102 * a227;
  a57 = a57 - a102;
  a181 = a181 * a66;
  a232 = a232 * a181;
  a57 = a57 + a232;
  a140 = a140 * a181;
  a57 = a57 + a140;
  a57 = a57 - a54;
  a57 = a89 - a57;
  a62 = a62 * a146;
  a61 = a61 * a59;
  a62 = a62 - a61;
  a57 = a57 - a62;
  a62 = a235 * a57;
  a219 = a219 - a62;
  a62 = a4 * a219;
  a62 = a99 + a62;
  a61 = a37 * a62;
  a147 = a147 / a238;
  a147 = a147 * a57;
  a235 = a235 * a237;
  a147 = a147 - a235;
  a4 = a4 * a147;
  a4 = a101 + a4;
  a235 = a42 * a4;
  a61 = a61 + a235;
  a104 = a104 * a91;
  a208 = a208 * a93;
  a104 = a104 + a208;
  a208 = a176 * a104;
  a208 = a97 - a208;
  a61 = a61 + a208;
  a61 = a94 * a61;
  a151 = a151 - a61;
  a107 = a107 + a151;
  a107 = a107 / a27;
  a61 = a1 * a107;
  a61 = a3 + a61;
  a9 = a9 + a61;
  a9 = a2 * a9;
  a9 = a0 + a9;
  res[0][0] = a9;
  a114 = cd_splat(2.0) * a114;
  a114 = a25 + a114;
  a9 = cd_splat(2.0) * a106;
  a114 = a114 + a9;
  a210 = a210 * a16;
  a9 = cd_vif0(a86, a210);
  a9 = a112 + a9;
  a9 = a9 + a113;
  a208 = a18 + a218;
  a235 = a90 + a228;
  a208 = a208 - a235;
  a208 = a30 * a208;
  a235 = a85 * a121;
  a237 = a205 * a226;
  a235 = a235 + a237;
  a237 = a176 * a206;
  a237 = a106 + a237;
  a235 = a235 - a237;
  a235 = a46 * a235;
  a208 = a208 + a235;
  a9 = a9 + a208;
  a235 = a44 + a225;
  a237 = a90 + a233;
  a235 = a235 - a237;
  a235 = a52 * a235;
  a237 = a221 * a38;
  a57 = a120 * a231;
  a237 = a237 + a57;
  a57 = a176 * a224;
  a57 = a106 + a57;
  a237 = a237 - a57;
  a237 = a70 * a237;
  a235 = a235 + a237;
  a9 = a9 + a235;
  a237 = a68 + a37;
  a90 = a90 + a104;
  a237 = a237 - a90;
  a237 = a76 * a237;
  a90 = a127 * a62;
  a57 = a24 * a4;
  a90 = a90 + a57;
  a57 = a176 * a223;
  a57 = a106 + a57;
  a90 = a90 - a57;
  a90 = a94 * a90;
  a237 = a237 + a90;
  a9 = a9 + a237;
  a9 = a9 / a27;
  a90 = a1 * a9;
  a90 = a25 + a90;
  a114 = a114 + a90;
  a114 = a2 * a114;
  a114 = a17 + a114;
  res[0][1] = a114;
  a12 = cd_splat(2.0) * a12;
  a12 = a23 + a12;
  a114 = cd_splat(2.0) * a176;
  a12 = a12 + a114;
  a81 = a81 * a210;
  a81 = cd_vif0(a86, a81);
  a78 = a78 * a103;
  a86 = cd_vif0(a86, a78);
  a81 = a81 - a86;
  a81 = a110 + a81;
  a206 = a206 * a208;
  a228 = a228 * a96;
  a206 = a206 - a228;
  a81 = a81 + a206;
  a224 = a224 * a235;
  a233 = a233 * a118;
  a224 = a224 - a233;
  a81 = a81 + a224;
  a223 = a223 * a237;
  a104 = a104 * a151;
  a223 = a223 - a104;
  a81 = a81 + a223;
  a81 = a81 / a92;
  a223 = a1 * a81;
  a223 = a23 + a223;
  a12 = a12 + a223;
  a12 = a2 * a12;
  a12 = a8 + a12;
  res[0][2] = a12;
  a40 = cd_splat(2.0) * a40;
  a40 = a51 + a40;
  a12 = cd_splat(2.0) * a121;
  a40 = a40 + a12;
  a12 = a83 * a83;
  a12 = a12 * a132;
  a104 = a130 * a12;
  a104 = a128 + a104;
  a12 = a12 * a135;
  a104 = a104 + a12;
  a12 = a199 * a199;
  a12 = a132 * a12;
  a224 = a130 * a12;
  a104 = a104 + a224;
  a12 = a135 * a12;
  a104 = a104 + a12;
  a12 = a149 * a149;
  a224 = a138 * a12;
  a233 = a137 * a224;
  a233 = a131 + a233;
  a224 = a224 * a143;
  a233 = a233 + a224;
  a224 = a179 * a179;
  a206 = a138 * a224;
  a228 = a137 * a206;
  a233 = a233 + a228;
  a206 = a143 * a206;
  a233 = a233 + a206;
  a12 = a12 * a144;
  a233 = a233 + a12;
  a224 = a224 * a144;
  a233 = a233 + a224;
  a224 = a132 * a199;
  a12 = a134 * a224;
  a206 = a111 * a12;
  a228 = cd_splat(2.0) * a206;
  a233 = a233 - a228;
  a228 = a83 * a132;
  a86 = a129 * a228;
  a78 = a111 * a86;
  a103 = cd_splat(2.0) * a78;
  a233 = a233 + a103;
  a228 = a134 * a228;
  a103 = a198 * a228;
  a210 = cd_splat(2.0) * a103;
  a233 = a233 + a210;
  a224 = a129 * a224;
  a210 = a198 * a224;
  a114 = cd_splat(2.0) * a210;
  a233 = a233 + a114;
  a233 = a233 + a104;
  a114 = a233 * a104;
  a78 = a78 - a206;
  a78 = a78 + a103;
  a78 = a78 + a210;
  a78 = a78 + a104;
  a210 = a78 * a78;
  a114 = a114 - a210;
  a104 = a104 / a114;
  a210 = a149 * a142;
  a210 = a210 * a28;
  a210 = a210 * a138;
  a149 = a149 * a145;
  a210 = a210 - a149;
  a149 = cd_splat(2.0) * a83;
  a149 = a149 * a129;
  a149 = a149 * a34;
  a149 = a149 * a132;
  a149 = a149 * a179;
  a149 = a149 * a121;
  a149 = a149 * a226;
  a210 = a210 + a149;
  a149 = a83 * a129;
  a149 = a149 * a34;
  a149 = a149 * a132;
  a149 = a149 * a179;
  a103 = a226 * a226;
  a149 = a149 * a103;
  a210 = a210 + a149;
  a149 = a83 * a134;
  a206 = a149 * a28;
  a206 = a206 * a132;
  a210 = a210 + a206;
  a206 = a136 * a179;
  a210 = a210 + a206;
  a206 = a153 * a179;
  a210 = a210 + a206;
  a206 = a154 * a199;
  a210 = a210 + a206;
  a206 = a155 * a199;
  a210 = a210 + a206;
  a179 = a156 * a179;
  a210 = a210 + a179;
  a179 = a111 * a47;
  a210 = a210 - a179;
  a179 = a121 * a226;
  a179 = cd_splat(2.0) * a179;
  a206 = a179 * a12;
  a206 = a206 * a198;
  a210 = a210 - a206;
  a206 = a12 * a198;
  a206 = a206 * a103;
  a210 = a210 - a206;
  a103 = a111 * a103;
  a206 = a228 * a103;
  a210 = a210 - a206;
  a179 = a111 * a179;
  a206 = a228 * a179;
  a210 = a210 - a206;
  a103 = a224 * a103;
  a210 = a210 - a103;
  a179 = a224 * a179;
  a210 = a210 - a179;
  a83 = a83 * a157;
  a210 = a210 - a83;
  a210 = a150 - a210;
  a85 = a85 * a208;
  a218 = a218 * a96;
  a85 = a85 - a218;
  a210 = a210 - a85;
  a104 = a104 * a210;
  a78 = a78 / a114;
  a149 = a149 * a50;
  a85 = a199 * a152;
  a149 = a149 + a85;
  a199 = a199 * a158;
  a149 = a149 + a199;
  a199 = a121 * a121;
  a198 = a198 * a199;
  a12 = a198 * a12;
  a149 = a149 + a12;
  a198 = a198 * a86;
  a149 = a149 - a198;
  a111 = a111 * a199;
  a228 = a228 * a111;
  a149 = a149 + a228;
  a224 = a224 * a111;
  a149 = a149 + a224;
  a149 = a149 - a83;
  a149 = a41 - a149;
  a205 = a205 * a208;
  a217 = a217 * a96;
  a205 = a205 - a217;
  a149 = a149 - a205;
  a205 = a78 * a149;
  a104 = a104 - a205;
  a205 = a1 * a104;
  a205 = a51 + a205;
  a40 = a40 + a205;
  a40 = a2 * a40;
  a40 = a32 + a40;
  res[0][3] = a40;
  a148 = cd_splat(2.0) * a148;
  a148 = a53 + a148;
  a40 = cd_splat(2.0) * a226;
  a148 = a148 + a40;
  a233 = a233 / a114;
  a233 = a233 * a149;
  a78 = a78 * a210;
  a233 = a233 - a78;
  a78 = a1 * a233;
  a78 = a53 + a78;
  a148 = a148 + a78;
  a148 = a2 * a148;
  a148 = a36 + a148;
  res[0][4] = a148;
  a64 = cd_splat(2.0) * a64;
  a64 = a75 + a64;
  a148 = cd_splat(2.0) * a38;
  a64 = a64 + a148;
  a148 = a108 * a108;
  a148 = a148 * a162;
  a210 = a160 * a148;
  a210 = a139 + a210;
  a148 = a148 * a165;
  a210 = a210 + a148;
  a148 = a123 * a123;
  a148 = a162 * a148;
  a149 = a160 * a148;
  a210 = a210 + a149;
  a148 = a165 * a148;
  a210 = a210 + a148;
  a148 = a117 * a117;
  a149 = a168 * a148;
  a114 = a167 * a149;
  a114 = a161 + a114;
  a149 = a149 * a173;
  a114 = a114 + a149;
  a149 = a126 * a126;
  a40 = a168 * a149;
  a217 = a167 * a40;
  a114 = a114 + a217;
  a40 = a173 * a40;
  a114 = a114 + a40;
  a148 = a148 * a174;
  a114 = a114 + a148;
  a149 = a149 * a174;
  a114 = a114 + a149;
  a149 = a162 * a123;
  a148 = a164 * a149;
  a40 = a229 * a148;
  a217 = cd_splat(2.0) * a40;
  a114 = a114 - a217;
  a217 = a108 * a162;
  a96 = a159 * a217;
  a208 = a229 * a96;
  a83 = cd_splat(2.0) * a208;
  a114 = a114 + a83;
  a217 = a164 * a217;
  a83 = a119 * a217;
  a224 = cd_splat(2.0) * a83;
  a114 = a114 + a224;
  a149 = a159 * a149;
  a224 = a119 * a149;
  a111 = cd_splat(2.0) * a224;
  a114 = a114 + a111;
  a114 = a114 + a210;
  a111 = a114 * a210;
  a208 = a208 - a40;
  a208 = a208 + a83;
  a208 = a208 + a224;
  a208 = a208 + a210;
  a224 = a208 * a208;
  a111 = a111 - a224;
  a210 = a210 / a111;
  a224 = a117 * a172;
  a224 = a224 * a28;
  a224 = a224 * a168;
  a117 = a117 * a175;
  a224 = a224 - a117;
  a117 = cd_splat(2.0) * a108;
  a117 = a117 * a159;
  a117 = a117 * a58;
  a117 = a117 * a162;
  a117 = a117 * a126;
  a117 = a117 * a38;
  a117 = a117 * a231;
  a224 = a224 + a117;
  a117 = a108 * a159;
  a117 = a117 * a58;
  a117 = a117 * a162;
  a117 = a117 * a126;
  a83 = a231 * a231;
  a117 = a117 * a83;
  a224 = a224 + a117;
  a117 = a108 * a164;
  a40 = a117 * a28;
  a40 = a40 * a162;
  a224 = a224 + a40;
  a40 = a166 * a126;
  a224 = a224 + a40;
  a40 = a183 * a126;
  a224 = a224 + a40;
  a40 = a184 * a123;
  a224 = a224 + a40;
  a40 = a185 * a123;
  a224 = a224 + a40;
  a126 = a186 * a126;
  a224 = a224 + a126;
  a126 = a229 * a71;
  a224 = a224 - a126;
  a126 = a38 * a231;
  a126 = cd_splat(2.0) * a126;
  a40 = a126 * a148;
  a40 = a40 * a119;
  a224 = a224 - a40;
  a40 = a148 * a119;
  a40 = a40 * a83;
  a224 = a224 - a40;
  a83 = a229 * a83;
  a40 = a217 * a83;
  a224 = a224 - a40;
  a126 = a229 * a126;
  a40 = a217 * a126;
  a224 = a224 - a40;
  a83 = a149 * a83;
  a224 = a224 - a83;
  a126 = a149 * a126;
  a224 = a224 - a126;
  a108 = a108 * a187;
  a224 = a224 - a108;
  a224 = a180 - a224;
  a221 = a221 * a235;
  a225 = a225 * a118;
  a221 = a221 - a225;
  a224 = a224 - a221;
  a210 = a210 * a224;
  a208 = a208 / a111;
  a117 = a117 * a74;
  a221 = a123 * a182;
  a117 = a117 + a221;
  a123 = a123 * a188;
  a117 = a117 + a123;
  a123 = a38 * a38;
  a119 = a119 * a123;
  a148 = a119 * a148;
  a117 = a117 + a148;
  a119 = a119 * a96;
  a117 = a117 - a119;
  a229 = a229 * a123;
  a217 = a217 * a229;
  a117 = a117 + a217;
  a149 = a149 * a229;
  a117 = a117 + a149;
  a117 = a117 - a108;
  a117 = a65 - a117;
  a120 = a120 * a235;
  a125 = a125 * a118;
  a120 = a120 - a125;
  a117 = a117 - a120;
  a120 = a208 * a117;
  a210 = a210 - a120;
  a120 = a1 * a210;
  a120 = a75 + a120;
  a64 = a64 + a120;
  a64 = a2 * a64;
  a64 = a56 + a64;
  res[0][5] = a64;
  a178 = cd_splat(2.0) * a178;
  a178 = a77 + a178;
  a64 = cd_splat(2.0) * a231;
  a178 = a178 + a64;
  a114 = a114 / a111;
  a114 = a114 * a117;
  a208 = a208 * a224;
  a114 = a114 - a208;
  a208 = a1 * a114;
  a208 = a77 + a208;
  a178 = a178 + a208;
  a178 = a2 * a178;
  a178 = a60 + a178;
  res[0][6] = a178;
  a88 = cd_splat(2.0) * a88;
  a88 = a99 + a88;
  a178 = cd_splat(2.0) * a62;
  a88 = a88 + a178;
  a178 = a124 * a124;
  a178 = a178 * a191;
  a224 = a189 * a178;
  a224 = a177 + a224;
  a178 = a178 * a194;
  a224 = a224 + a178;
  a178 = a35 * a35;
  a178 = a191 * a178;
  a117 = a189 * a178;
  a224 = a224 + a117;
  a178 = a194 * a178;
  a224 = a224 + a178;
  a178 = a33 * a33;
  a117 = a197 * a178;
  a111 = a196 * a117;
  a111 = a190 + a111;
  a117 = a117 * a202;
  a111 = a111 + a117;
  a117 = a48 * a48;
  a64 = a197 * a117;
  a125 = a196 * a64;
  a111 = a111 + a125;
  a64 = a202 * a64;
  a111 = a111 + a64;
  a178 = a178 * a203;
  a111 = a111 + a178;
  a117 = a117 * a203;
  a111 = a111 + a117;
  a117 = a191 * a35;
  a178 = a193 * a117;
  a64 = a234 * a178;
  a125 = cd_splat(2.0) * a64;
  a111 = a111 - a125;
  a125 = a124 * a191;
  a118 = a169 * a125;
  a235 = a234 * a118;
  a108 = cd_splat(2.0) * a235;
  a111 = a111 + a108;
  a125 = a193 * a125;
  a108 = a100 * a125;
  a149 = cd_splat(2.0) * a108;
  a111 = a111 + a149;
  a117 = a169 * a117;
  a149 = a100 * a117;
  a229 = cd_splat(2.0) * a149;
  a111 = a111 + a229;
  a111 = a111 + a224;
  a229 = a111 * a224;
  a235 = a235 - a64;
  a235 = a235 + a108;
  a235 = a235 + a149;
  a235 = a235 + a224;
  a149 = a235 * a235;
  a229 = a229 - a149;
  a224 = a224 / a229;
  a149 = a33 * a201;
  a149 = a149 * a28;
  a149 = a149 * a197;
  a33 = a33 * a204;
  a149 = a149 - a33;
  a33 = cd_splat(2.0) * a124;
  a33 = a33 * a169;
  a33 = a33 * a82;
  a33 = a33 * a191;
  a33 = a33 * a48;
  a33 = a33 * a62;
  a33 = a33 * a4;
  a149 = a149 + a33;
  a33 = a124 * a169;
  a33 = a33 * a82;
  a33 = a33 * a191;
  a33 = a33 * a48;
  a108 = a4 * a4;
  a33 = a33 * a108;
  a149 = a149 + a33;
  a33 = a124 * a193;
  a64 = a33 * a28;
  a64 = a64 * a191;
  a149 = a149 + a64;
  a64 = a195 * a48;
  a149 = a149 + a64;
  a64 = a212 * a48;
  a149 = a149 + a64;
  a64 = a213 * a35;
  a149 = a149 + a64;
  a64 = a214 * a35;
  a149 = a149 + a64;
  a48 = a215 * a48;
  a149 = a149 + a48;
  a48 = a234 * a14;
  a149 = a149 - a48;
  a48 = a62 * a4;
  a48 = cd_splat(2.0) * a48;
  a64 = a48 * a178;
  a64 = a64 * a100;
  a149 = a149 - a64;
  a64 = a178 * a100;
  a64 = a64 * a108;
  a149 = a149 - a64;
  a108 = a234 * a108;
  a64 = a125 * a108;
  a149 = a149 - a64;
  a48 = a234 * a48;
  a64 = a125 * a48;
  a149 = a149 - a64;
  a108 = a117 * a108;
  a149 = a149 - a108;
  a48 = a117 * a48;
  a149 = a149 - a48;
  a124 = a124 * a95;
  a149 = a149 - a124;
  a149 = a209 - a149;
  a127 = a127 * a237;
  a37 = a37 * a151;
  a127 = a127 - a37;
  a149 = a149 - a127;
  a224 = a224 * a149;
  a235 = a235 / a229;
  a33 = a33 * a98;
  a127 = a35 * a211;
  a33 = a33 + a127;
  a35 = a35 * a216;
  a33 = a33 + a35;
  a35 = a62 * a62;
  a100 = a100 * a35;
  a178 = a100 * a178;
  a33 = a33 + a178;
  a100 = a100 * a118;
  a33 = a33 - a100;
  a234 = a234 * a35;
  a125 = a125 * a234;
  a33 = a33 + a125;
  a117 = a117 * a234;
  a33 = a33 + a117;
  a33 = a33 - a124;
  a33 = a89 - a33;
  a24 = a24 * a237;
  a42 = a42 * a151;
  a24 = a24 - a42;
  a33 = a33 - a24;
  a24 = a235 * a33;
  a224 = a224 - a24;
  a24 = a1 * a224;
  a24 = a99 + a24;
  a88 = a88 + a24;
  a88 = a2 * a88;
  a88 = a80 + a88;
  res[0][7] = a88;
  a207 = cd_splat(2.0) * a207;
  a207 = a101 + a207;
  a88 = cd_splat(2.0) * a4;
  a207 = a207 + a88;
  a111 = a111 / a229;
  a111 = a111 * a33;
  a235 = a235 * a149;
  a111 = a111 - a235;
  a235 = a1 * a111;
  a235 = a101 + a235;
  a207 = a207 + a235;
  a207 = a2 * a207;
  a207 = a84 + a207;
  res[0][8] = a207;
  a115 = cd_splat(2.0) * a115;
  a26 = a26 + a115;
  a107 = cd_splat(2.0) * a107;
  a26 = a26 + a107;
  a97 = a1 * a97;
  a0 = a0 + a97;
  a176 = a1 * a176;
  a8 = a8 + a176;
  a176 = cd_vcos(a8);
  a97 = a176 * a10;
  a8 = cd_vsin(a8);
  a107 = a8 * a13;
  a97 = a97 - a107;
  a107 = a0 + a97;
  a107 = a107 - a15;
  a107 = a7 * a107;
  a106 = a1 * a106;
  a17 = a17 + a106;
  a10 = a8 * a10;
  a13 = a176 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a107 = a107 + a13;
  a13 = -a107;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a107;
  a107 = a223 * a10;
  a107 = a61 - a107;
  a107 = a7 * a107;
  a20 = a223 * a97;
  a20 = a90 + a20;
  a20 = a16 * a20;
  a107 = a107 + a20;
  a22 = a22 * a107;
  a21 = a21 + a22;
  a21 = -a21;
  a6 = cd_vfmax(a6, a21);
  a7 = a6 * a7;
  a21 = cd_vif0(a13, a7);
  a5 = a5 + a21;
  a5 = a5 + a29;
  a121 = a1 * a121;
  a32 = a32 + a121;
  a121 = cd_vcos(a32);
  a29 = a121 * a34;
  a226 = a1 * a226;
  a36 = a36 + a226;
  a36 = a32 + a36;
  a226 = cd_vcos(a36);
  a21 = a226 * a39;
  a22 = a29 + a21;
  a31 = a31 + a22;
  a107 = a176 * a43;
  a20 = a8 * a45;
  a107 = a107 - a20;
  a20 = a0 + a107;
  a31 = a31 - a20;
  a31 = a30 * a31;
  a32 = cd_vsin(a32);
  a20 = a34 * a32;
  a36 = cd_vsin(a36);
  a39 = a39 * a36;
  a106 = a20 + a39;
  a15 = a106 * a205;
  a115 = a39 * a78;
  a15 = a15 + a115;
  a43 = a8 * a43;
  a45 = a176 * a45;
  a43 = a43 + a45;
  a45 = a223 * a43;
  a45 = a61 - a45;
  a15 = a15 + a45;
  a15 = a46 * a15;
  a31 = a31 - a15;
  a5 = a5 + a31;
  a38 = a1 * a38;
  a56 = a56 + a38;
  a38 = cd_vcos(a56);
  a15 = a38 * a58;
  a231 = a1 * a231;
  a60 = a60 + a231;
  a60 = a56 + a60;
  a231 = cd_vcos(a60);
  a45 = a231 * a63;
  a115 = a15 + a45;
  a55 = a55 + a115;
  a207 = a176 * a67;
  a149 = a8 * a69;
  a207 = a207 - a149;
  a149 = a0 + a207;
  a55 = a55 - a149;
  a55 = a52 * a55;
  a56 = cd_vsin(a56);
  a149 = a58 * a56;
  a60 = cd_vsin(a60);
  a63 = a63 * a60;
  a33 = a149 + a63;
  a229 = a33 * a120;
  a88 = a63 * a208;
  a229 = a229 + a88;
  a67 = a8 * a67;
  a69 = a176 * a69;
  a67 = a67 + a69;
  a69 = a223 * a67;
  a69 = a61 - a69;
  a229 = a229 + a69;
  a229 = a70 * a229;
  a55 = a55 - a229;
  a5 = a5 + a55;
  a62 = a1 * a62;
  a80 = a80 + a62;
  a62 = cd_vcos(a80);
  a229 = a62 * a82;
  a1 = a1 * a4;
  a84 = a84 + a1;
  a84 = a80 + a84;
  a1 = cd_vcos(a84);
  a4 = a1 * a87;
  a69 = a229 + a4;
  a79 = a79 + a69;
  a88 = a176 * a91;
  a42 = a8 * a93;
  a88 = a88 - a42;
  a0 = a0 + a88;
  a79 = a79 - a0;
  a79 = a76 * a79;
  a80 = cd_vsin(a80);
  a0 = a82 * a80;
  a84 = cd_vsin(a84);
  a87 = a87 * a84;
  a42 = a0 + a87;
  a151 = a42 * a24;
  a237 = a87 * a235;
  a151 = a151 + a237;
  a8 = a8 * a91;
  a176 = a176 * a93;
  a8 = a8 + a176;
  a176 = a223 * a8;
  a61 = a61 - a176;
  a151 = a151 + a61;
  a151 = a94 * a151;
  a79 = a79 - a151;
  a5 = a5 + a79;
  a5 = a5 / a27;
  a26 = a26 + a5;
  a26 = a2 * a26;
  a3 = a3 + a26;
  res[0][9] = a3;
  a109 = cd_splat(2.0) * a109;
  a19 = a19 + a109;
  a9 = cd_splat(2.0) * a9;
  a19 = a19 + a9;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a112 = a112 + a16;
  a112 = a112 + a113;
  a18 = a18 + a106;
  a113 = a17 + a43;
  a18 = a18 - a113;
  a30 = a30 * a18;
  a18 = a22 * a205;
  a113 = a21 * a78;
  a18 = a18 + a113;
  a113 = a223 * a107;
  a113 = a90 + a113;
  a18 = a18 - a113;
  a46 = a46 * a18;
  a30 = a30 + a46;
  a112 = a112 + a30;
  a44 = a44 + a33;
  a46 = a17 + a67;
  a44 = a44 - a46;
  a52 = a52 * a44;
  a44 = a115 * a120;
  a46 = a45 * a208;
  a44 = a44 + a46;
  a46 = a223 * a207;
  a46 = a90 + a46;
  a44 = a44 - a46;
  a70 = a70 * a44;
  a52 = a52 + a70;
  a112 = a112 + a52;
  a68 = a68 + a42;
  a17 = a17 + a8;
  a68 = a68 - a17;
  a76 = a76 * a68;
  a68 = a69 * a24;
  a17 = a4 * a235;
  a68 = a68 + a17;
  a223 = a223 * a88;
  a90 = a90 + a223;
  a68 = a68 - a90;
  a94 = a94 * a68;
  a76 = a76 + a94;
  a112 = a112 + a76;
  a112 = a112 / a27;
  a19 = a19 + a112;
  a19 = a2 * a19;
  a25 = a25 + a19;
  res[0][10] = a25;
  a105 = cd_splat(2.0) * a105;
  a11 = a11 + a105;
  a81 = cd_splat(2.0) * a81;
  a11 = a11 + a81;
  a97 = a97 * a6;
  a97 = cd_vif0(a13, a97);
  a10 = a10 * a7;
  a13 = cd_vif0(a13, a10);
  a97 = a97 - a13;
  a110 = a110 + a97;
  a107 = a107 * a30;
  a43 = a43 * a31;
  a107 = a107 - a43;
  a110 = a110 + a107;
  a207 = a207 * a52;
  a67 = a67 * a55;
  a207 = a207 - a67;
  a110 = a110 + a207;
  a88 = a88 * a76;
  a8 = a8 * a79;
  a88 = a88 - a8;
  a110 = a110 + a88;
  a110 = a110 / a92;
  a11 = a11 + a110;
  a11 = a2 * a11;
  a23 = a23 + a11;
  res[0][11] = a23;
  a220 = cd_splat(2.0) * a220;
  a133 = a133 + a220;
  a104 = cd_splat(2.0) * a104;
  a133 = a133 + a104;
  a104 = a226 * a226;
  a104 = a104 * a132;
  a220 = a130 * a104;
  a128 = a128 + a220;
  a104 = a104 * a135;
  a128 = a128 + a104;
  a104 = a36 * a36;
  a104 = a132 * a104;
  a130 = a130 * a104;
  a128 = a128 + a130;
  a135 = a135 * a104;
  a128 = a128 + a135;
  a135 = a121 * a121;
  a104 = a138 * a135;
  a130 = a137 * a104;
  a131 = a131 + a130;
  a104 = a104 * a143;
  a131 = a131 + a104;
  a104 = a32 * a32;
  a130 = a138 * a104;
  a137 = a137 * a130;
  a131 = a131 + a137;
  a143 = a143 * a130;
  a131 = a131 + a143;
  a135 = a135 * a144;
  a131 = a131 + a135;
  a104 = a104 * a144;
  a131 = a131 + a104;
  a104 = a132 * a36;
  a144 = a134 * a104;
  a135 = a29 * a144;
  a143 = cd_splat(2.0) * a135;
  a131 = a131 - a143;
  a143 = a226 * a132;
  a130 = a129 * a143;
  a137 = a29 * a130;
  a220 = cd_splat(2.0) * a137;
  a131 = a131 + a220;
  a143 = a134 * a143;
  a220 = a20 * a143;
  a23 = cd_splat(2.0) * a220;
  a131 = a131 + a23;
  a104 = a129 * a104;
  a23 = a20 * a104;
  a11 = cd_splat(2.0) * a23;
  a131 = a131 + a11;
  a131 = a131 + a128;
  a11 = a131 * a128;
  a137 = a137 - a135;
  a137 = a137 + a220;
  a137 = a137 + a23;
  a137 = a137 + a128;
  a23 = a137 * a137;
  a11 = a11 - a23;
  a128 = a128 / a11;
  a142 = a121 * a142;
  a142 = a142 * a28;
  a142 = a142 * a138;
  a121 = a121 * a145;
  a142 = a142 - a121;
  a121 = cd_splat(2.0) * a226;
  a121 = a121 * a129;
  a121 = a121 * a34;
  a121 = a121 * a132;
  a121 = a121 * a32;
  a121 = a121 * a205;
  a121 = a121 * a78;
  a142 = a142 + a121;
  a129 = a226 * a129;
  a129 = a129 * a34;
  a129 = a129 * a132;
  a129 = a129 * a32;
  a34 = a78 * a78;
  a129 = a129 * a34;
  a142 = a142 + a129;
  a134 = a226 * a134;
  a129 = a134 * a28;
  a129 = a129 * a132;
  a142 = a142 + a129;
  a136 = a136 * a32;
  a142 = a142 + a136;
  a153 = a153 * a32;
  a142 = a142 + a153;
  a154 = a154 * a36;
  a142 = a142 + a154;
  a155 = a155 * a36;
  a142 = a142 + a155;
  a156 = a156 * a32;
  a142 = a142 + a156;
  a47 = a29 * a47;
  a142 = a142 - a47;
  a78 = a205 * a78;
  a78 = cd_splat(2.0) * a78;
  a47 = a78 * a144;
  a47 = a47 * a20;
  a142 = a142 - a47;
  a47 = a144 * a20;
  a47 = a47 * a34;
  a142 = a142 - a47;
  a34 = a29 * a34;
  a47 = a143 * a34;
  a142 = a142 - a47;
  a78 = a29 * a78;
  a47 = a143 * a78;
  a142 = a142 - a47;
  a34 = a104 * a34;
  a142 = a142 - a34;
  a78 = a104 * a78;
  a142 = a142 - a78;
  a226 = a226 * a157;
  a142 = a142 - a226;
  a150 = a150 - a142;
  a22 = a22 * a30;
  a106 = a106 * a31;
  a22 = a22 - a106;
  a150 = a150 - a22;
  a128 = a128 * a150;
  a137 = a137 / a11;
  a134 = a134 * a50;
  a152 = a36 * a152;
  a134 = a134 + a152;
  a36 = a36 * a158;
  a134 = a134 + a36;
  a205 = a205 * a205;
  a20 = a20 * a205;
  a144 = a20 * a144;
  a134 = a134 + a144;
  a20 = a20 * a130;
  a134 = a134 - a20;
  a29 = a29 * a205;
  a143 = a143 * a29;
  a134 = a134 + a143;
  a104 = a104 * a29;
  a134 = a134 + a104;
  a134 = a134 - a226;
  a41 = a41 - a134;
  a21 = a21 * a30;
  a39 = a39 * a31;
  a21 = a21 - a39;
  a41 = a41 - a21;
  a21 = a137 * a41;
  a128 = a128 - a21;
  a133 = a133 + a128;
  a133 = a2 * a133;
  a51 = a51 + a133;
  res[0][12] = a51;
  a222 = cd_splat(2.0) * a222;
  a141 = a141 + a222;
  a233 = cd_splat(2.0) * a233;
  a141 = a141 + a233;
  a131 = a131 / a11;
  a131 = a131 * a41;
  a137 = a137 * a150;
  a131 = a131 - a137;
  a141 = a141 + a131;
  a141 = a2 * a141;
  a53 = a53 + a141;
  res[0][13] = a53;
  a122 = cd_splat(2.0) * a122;
  a163 = a163 + a122;
  a210 = cd_splat(2.0) * a210;
  a163 = a163 + a210;
  a210 = a231 * a231;
  a210 = a210 * a162;
  a122 = a160 * a210;
  a139 = a139 + a122;
  a210 = a210 * a165;
  a139 = a139 + a210;
  a210 = a60 * a60;
  a210 = a162 * a210;
  a160 = a160 * a210;
  a139 = a139 + a160;
  a165 = a165 * a210;
  a139 = a139 + a165;
  a165 = a38 * a38;
  a210 = a168 * a165;
  a160 = a167 * a210;
  a161 = a161 + a160;
  a210 = a210 * a173;
  a161 = a161 + a210;
  a210 = a56 * a56;
  a160 = a168 * a210;
  a167 = a167 * a160;
  a161 = a161 + a167;
  a173 = a173 * a160;
  a161 = a161 + a173;
  a165 = a165 * a174;
  a161 = a161 + a165;
  a210 = a210 * a174;
  a161 = a161 + a210;
  a210 = a162 * a60;
  a174 = a164 * a210;
  a165 = a15 * a174;
  a173 = cd_splat(2.0) * a165;
  a161 = a161 - a173;
  a173 = a231 * a162;
  a160 = a159 * a173;
  a167 = a15 * a160;
  a122 = cd_splat(2.0) * a167;
  a161 = a161 + a122;
  a173 = a164 * a173;
  a122 = a149 * a173;
  a53 = cd_splat(2.0) * a122;
  a161 = a161 + a53;
  a210 = a159 * a210;
  a53 = a149 * a210;
  a141 = cd_splat(2.0) * a53;
  a161 = a161 + a141;
  a161 = a161 + a139;
  a141 = a161 * a139;
  a167 = a167 - a165;
  a167 = a167 + a122;
  a167 = a167 + a53;
  a167 = a167 + a139;
  a53 = a167 * a167;
  a141 = a141 - a53;
  a139 = a139 / a141;
  a172 = a38 * a172;
  a172 = a172 * a28;
  a172 = a172 * a168;
  a38 = a38 * a175;
  a172 = a172 - a38;
  a38 = cd_splat(2.0) * a231;
  a38 = a38 * a159;
  a38 = a38 * a58;
  a38 = a38 * a162;
  a38 = a38 * a56;
  a38 = a38 * a120;
  a38 = a38 * a208;
  a172 = a172 + a38;
  a159 = a231 * a159;
  a159 = a159 * a58;
  a159 = a159 * a162;
  a159 = a159 * a56;
  a58 = a208 * a208;
  a159 = a159 * a58;
  a172 = a172 + a159;
  a164 = a231 * a164;
  a159 = a164 * a28;
  a159 = a159 * a162;
  a172 = a172 + a159;
  a166 = a166 * a56;
  a172 = a172 + a166;
  a183 = a183 * a56;
  a172 = a172 + a183;
  a184 = a184 * a60;
  a172 = a172 + a184;
  a185 = a185 * a60;
  a172 = a172 + a185;
  a186 = a186 * a56;
  a172 = a172 + a186;
  a71 = a15 * a71;
  a172 = a172 - a71;
  a208 = a120 * a208;
  a208 = cd_splat(2.0) * a208;
  a71 = a208 * a174;
  a71 = a71 * a149;
  a172 = a172 - a71;
  a71 = a174 * a149;
  a71 = a71 * a58;
  a172 = a172 - a71;
  a58 = a15 * a58;
  a71 = a173 * a58;
  a172 = a172 - a71;
  a208 = a15 * a208;
  a71 = a173 * a208;
  a172 = a172 - a71;
  a58 = a210 * a58;
  a172 = a172 - a58;
  a208 = a210 * a208;
  a172 = a172 - a208;
  a231 = a231 * a187;
  a172 = a172 - a231;
  a180 = a180 - a172;
  a115 = a115 * a52;
  a33 = a33 * a55;
  a115 = a115 - a33;
  a180 = a180 - a115;
  a139 = a139 * a180;
  a167 = a167 / a141;
  a164 = a164 * a74;
  a182 = a60 * a182;
  a164 = a164 + a182;
  a60 = a60 * a188;
  a164 = a164 + a60;
  a120 = a120 * a120;
  a149 = a149 * a120;
  a174 = a149 * a174;
  a164 = a164 + a174;
  a149 = a149 * a160;
  a164 = a164 - a149;
  a15 = a15 * a120;
  a173 = a173 * a15;
  a164 = a164 + a173;
  a210 = a210 * a15;
  a164 = a164 + a210;
  a164 = a164 - a231;
  a65 = a65 - a164;
  a45 = a45 * a52;
  a63 = a63 * a55;
  a45 = a45 - a63;
  a65 = a65 - a45;
  a45 = a167 * a65;
  a139 = a139 - a45;
  a163 = a163 + a139;
  a163 = a2 * a163;
  a75 = a75 + a163;
  res[0][14] = a75;
  a116 = cd_splat(2.0) * a116;
  a171 = a171 + a116;
  a114 = cd_splat(2.0) * a114;
  a171 = a171 + a114;
  a161 = a161 / a141;
  a161 = a161 * a65;
  a167 = a167 * a180;
  a161 = a161 - a167;
  a171 = a171 + a161;
  a171 = a2 * a171;
  a77 = a77 + a171;
  res[0][15] = a77;
  a219 = cd_splat(2.0) * a219;
  a192 = a192 + a219;
  a224 = cd_splat(2.0) * a224;
  a192 = a192 + a224;
  a224 = a1 * a1;
  a224 = a224 * a191;
  a219 = a189 * a224;
  a177 = a177 + a219;
  a224 = a224 * a194;
  a177 = a177 + a224;
  a224 = a84 * a84;
  a224 = a191 * a224;
  a189 = a189 * a224;
  a177 = a177 + a189;
  a194 = a194 * a224;
  a177 = a177 + a194;
  a194 = a62 * a62;
  a224 = a197 * a194;
  a189 = a196 * a224;
  a190 = a190 + a189;
  a224 = a224 * a202;
  a190 = a190 + a224;
  a224 = a80 * a80;
  a189 = a197 * a224;
  a196 = a196 * a189;
  a190 = a190 + a196;
  a202 = a202 * a189;
  a190 = a190 + a202;
  a194 = a194 * a203;
  a190 = a190 + a194;
  a224 = a224 * a203;
  a190 = a190 + a224;
  a224 = a191 * a84;
  a203 = a193 * a224;
  a194 = a229 * a203;
  a202 = cd_splat(2.0) * a194;
  a190 = a190 - a202;
  a202 = a1 * a191;
  a189 = a169 * a202;
  a196 = a229 * a189;
  a219 = cd_splat(2.0) * a196;
  a190 = a190 + a219;
  a202 = a193 * a202;
  a219 = a0 * a202;
  a77 = cd_splat(2.0) * a219;
  a190 = a190 + a77;
  a224 = a169 * a224;
  a77 = a0 * a224;
  a171 = cd_splat(2.0) * a77;
  a190 = a190 + a171;
  a190 = a190 + a177;
  a171 = a190 * a177;
  a196 = a196 - a194;
  a196 = a196 + a219;
  a196 = a196 + a77;
  a196 = a196 + a177;
  a77 = a196 * a196;
  a171 = a171 - a77;
  a177 = a177 / a171;
  a201 = a62 * a201;
  a201 = a201 * a28;
  a201 = a201 * a197;
  a62 = a62 * a204;
  a201 = a201 - a62;
  a62 = cd_splat(2.0) * a1;
  a62 = a62 * a169;
  a62 = a62 * a82;
  a62 = a62 * a191;
  a62 = a62 * a80;
  a62 = a62 * a24;
  a62 = a62 * a235;
  a201 = a201 + a62;
  a169 = a1 * a169;
  a169 = a169 * a82;
  a169 = a169 * a191;
  a169 = a169 * a80;
  a82 = a235 * a235;
  a169 = a169 * a82;
  a201 = a201 + a169;
  a193 = a1 * a193;
  a28 = a193 * a28;
  a28 = a28 * a191;
  a201 = a201 + a28;
  a195 = a195 * a80;
  a201 = a201 + a195;
  a212 = a212 * a80;
  a201 = a201 + a212;
  a213 = a213 * a84;
  a201 = a201 + a213;
  a214 = a214 * a84;
  a201 = a201 + a214;
  a215 = a215 * a80;
  a201 = a201 + a215;
  a14 = a229 * a14;
  a201 = a201 - a14;
  a235 = a24 * a235;
  a235 = cd_splat(2.0) * a235;
  a14 = a235 * a203;
  a14 = a14 * a0;
  a201 = a201 - a14;
  a14 = a203 * a0;
  a14 = a14 * a82;
  a201 = a201 - a14;
  a82 = a229 * a82;
  a14 = a202 * a82;
  a201 = a201 - a14;
  a235 = a229 * a235;
  a14 = a202 * a235;
  a201 = a201 - a14;
  a82 = a224 * a82;
  a201 = a201 - a82;
  a235 = a224 * a235;
  a201 = a201 - a235;
  a1 = a1 * a95;
  a201 = a201 - a1;
  a209 = a209 - a201;
  a69 = a69 * a76;
  a42 = a42 * a79;
  a69 = a69 - a42;
  a209 = a209 - a69;
  a177 = a177 * a209;
  a196 = a196 / a171;
  a193 = a193 * a98;
  a211 = a84 * a211;
  a193 = a193 + a211;
  a84 = a84 * a216;
  a193 = a193 + a84;
  a24 = a24 * a24;
  a0 = a0 * a24;
  a203 = a0 * a203;
  a193 = a193 + a203;
  a0 = a0 * a189;
  a193 = a193 - a0;
  a229 = a229 * a24;
  a202 = a202 * a229;
  a193 = a193 + a202;
  a224 = a224 * a229;
  a193 = a193 + a224;
  a193 = a193 - a1;
  a89 = a89 - a193;
  a4 = a4 * a76;
  a87 = a87 * a79;
  a4 = a4 - a87;
  a89 = a89 - a4;
  a4 = a196 * a89;
  a177 = a177 - a4;
  a192 = a192 + a177;
  a192 = a2 * a192;
  a99 = a99 + a192;
  res[0][16] = a99;
  a147 = cd_splat(2.0) * a147;
  a200 = a200 + a147;
  a111 = cd_splat(2.0) * a111;
  a200 = a200 + a111;
  a190 = a190 / a171;
  a190 = a190 * a89;
  a196 = a196 * a209;
  a190 = a190 - a196;
  a200 = a200 + a190;
  a2 = a2 * a200;
  a101 = a101 + a2;
  res[0][17] = a101;
}
static void three_arm_FFF_fmeas_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19;
  a0 = arg[3][14];
  a1 = arg[3][0];
  a2 = arg[0][3];
  a3 = cd_vcos(a2);
  a4 = arg[3][2];
  a3 = a3 * a4;
  a5 = arg[0][4];
  a5 = a2 + a5;
  a6 = cd_vcos(a5);
  a7 = arg[3][3];
  a6 = a6 * a7;
  a3 = a3 + a6;
  a1 = a1 + a3;
  a8 = arg[0][0];
  a9 = arg[0][2];
  a10 = cd_vcos(a9);
  a11 = arg[3][12];
  a12 = a10 * a11;
  a9 = cd_vsin(a9);
  a13 = arg[3][13];
  a14 = a9 * a13;
  a12 = a12 - a14;
  a14 = a8 + a12;
  a1 = a1 - a14;
  a1 = a0 * a1;
  a14 = arg[3][15];
  a2 = cd_vsin(a2);
  a4 = a4 * a2;
  a5 = cd_vsin(a5);
  a7 = a7 * a5;
  a4 = a4 + a7;
  a5 = arg[0][12];
  a2 = a4 * a5;
  a15 = arg[0][13];
  a7 = a7 * a15;
  a2 = a2 + a7;
  a7 = arg[0][9];
  a16 = arg[0][11];
  a11 = a9 * a11;
  a13 = a10 * a13;
  a11 = a11 + a13;
  a13 = a16 * a11;
  a13 = a7 - a13;
  a2 = a2 + a13;
  a2 = a14 * a2;
  a1 = a1 - a2;
  res[0][0] = a1;
  a1 = arg[3][1];
  a1 = a1 + a4;
  a4 = arg[0][1];
  a11 = a4 + a11;
  a1 = a1 - a11;
  a0 = a0 * a1;
  a3 = a3 * a5;
  a6 = a6 * a15;
  a3 = a3 + a6;
  a6 = arg[0][10];
  a12 = a16 * a12;
  a12 = a6 + a12;
  a3 = a3 - a12;
  a14 = a14 * a3;
  a0 = a0 + a14;
  res[0][1] = a0;
  a0 = arg[3][31];
  a14 = arg[3][17];
  a3 = arg[0][5];
  a12 = cd_vcos(a3);
  a15 = arg[3][19];
  a12 = a12 * a15;
  a5 = arg[0][6];
  a5 = a3 + a5;
  a1 = cd_vcos(a5);
  a11 = arg[3][20];
  a1 = a1 * a11;
  a12 = a12 + a1;
  a14 = a14 + a12;
  a2 = arg[3][29];
  a13 = a10 * a2;
  a17 = arg[3][30];
  a18 = a9 * a17;
  a13 = a13 - a18;
  a18 = a8 + a13;
  a14 = a14 - a18;
  a14 = a0 * a14;
  a18 = arg[3][32];
  a3 = cd_vsin(a3);
  a15 = a15 * a3;
  a5 = cd_vsin(a5);
  a11 = a11 * a5;
  a15 = a15 + a11;
  a5 = arg[0][14];
  a3 = a15 * a5;
  a19 = arg[0][15];
  a11 = a11 * a19;
  a3 = a3 + a11;
  a2 = a9 * a2;
  a17 = a10 * a17;
  a2 = a2 + a17;
  a17 = a16 * a2;
  a17 = a7 - a17;
  a3 = a3 + a17;
  a3 = a18 * a3;
  a14 = a14 - a3;
  res[0][2] = a14;
  a14 = arg[3][18];
  a14 = a14 + a15;
  a2 = a4 + a2;
  a14 = a14 - a2;
  a0 = a0 * a14;
  a12 = a12 * a5;
  a1 = a1 * a19;
  a12 = a12 + a1;
  a13 = a16 * a13;
  a13 = a6 + a13;
  a12 = a12 - a13;
  a18 = a18 * a12;
  a0 = a0 + a18;
  res[0][3] = a0;
  a0 = arg[3][48];
  a18 = arg[3][34];
  a12 = arg[0][7];
  a13 = cd_vcos(a12);
  a1 = arg[3][36];
  a13 = a13 * a1;
  a19 = arg[0][8];
  a19 = a12 + a19;
  a5 = cd_vcos(a19);
  a14 = arg[3][37];
  a5 = a5 * a14;
  a13 = a13 + a5;
  a18 = a18 + a13;
  a2 = arg[3][46];
  a15 = a10 * a2;
  a3 = arg[3][47];
  a17 = a9 * a3;
  a15 = a15 - a17;
  a8 = a8 + a15;
  a18 = a18 - a8;
  a18 = a0 * a18;
  a8 = arg[3][49];
  a12 = cd_vsin(a12);
  a1 = a1 * a12;
  a19 = cd_vsin(a19);
  a14 = a14 * a19;
  a1 = a1 + a14;
  a19 = arg[0][16];
  a12 = a1 * a19;
  a17 = arg[0][17];
  a14 = a14 * a17;
  a12 = a12 + a14;
  a9 = a9 * a2;
  a10 = a10 * a3;
  a9 = a9 + a10;
  a10 = a16 * a9;
  a7 = a7 - a10;
  a12 = a12 + a7;
  a12 = a8 * a12;
  a18 = a18 - a12;
  res[0][4] = a18;
  a18 = arg[3][35];
  a18 = a18 + a1;
  a4 = a4 + a9;
  a18 = a18 - a4;
  a0 = a0 * a18;
  a13 = a13 * a19;
  a5 = a5 * a17;
  a13 = a13 + a5;
  a16 = a16 * a15;
  a6 = a6 + a16;
  a13 = a13 - a6;
  a8 = a8 * a13;
  a0 = a0 + a8;
  res[0][5] = a0;
}
static void three_arm_FFF_crecord_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82;
  a0 = arg[0][3];
  res[0][0] = a0;
  a1 = arg[0][4];
  res[0][1] = a1;
  a2 = arg[0][5];
  res[0][2] = a2;
  a3 = arg[0][6];
  res[0][3] = a3;
  a4 = arg[0][7];
  res[0][4] = a4;
  a5 = arg[0][8];
  res[0][5] = a5;
  a6 = arg[0][0];
  res[0][6] = a6;
  a7 = arg[0][1];
  res[0][7] = a7;
  a8 = arg[0][2];
  res[0][8] = a8;
  a9 = arg[0][12];
  res[0][9] = a9;
  a10 = arg[0][13];
  res[0][10] = a10;
  a11 = arg[0][14];
  res[0][11] = a11;
  a12 = arg[0][15];
  res[0][12] = a12;
  a13 = arg[0][16];
  res[0][13] = a13;
  a14 = arg[0][17];
  res[0][14] = a14;
  a15 = arg[0][9];
  res[0][15] = a15;
  a16 = arg[0][10];
  res[0][16] = a16;
  a17 = arg[0][11];
  res[0][17] = a17;
  a18 = arg[4][14];
  a19 = arg[4][0];
  a20 = cd_vcos(a0);
  a21 = arg[4][2];
  a22 = a20 * a21;
  a1 = a0 + a1;
  a23 = cd_vcos(a1);
  a24 = arg[4][3];
  a25 = a23 * a24;
  a26 = a22 + a25;
  a27 = a19 + a26;
  a28 = cd_vcos(a8);
  a29 = arg[4][12];
  a30 = a28 * a29;
  a8 = cd_vsin(a8);
  a31 = arg[4][13];
  a32 = a8 * a31;
  a30 = a30 - a32;
  a32 = a6 + a30;
  a32 = a27 - a32;
  a33 = a18 * a32;
  a34 = arg[4][15];
  a0 = cd_vsin(a0);
  a35 = a21 * a0;
  a1 = cd_vsin(a1);
  a24 = a24 * a1;
  a36 = a35 + a24;
  a37 = a36 * a9;
  a24 = a24 * a10;
  a37 = a37 + a24;
  a29 = a8 * a29;
  a31 = a28 * a31;
  a29 = a29 + a31;
  a31 = a17 * a29;
  a31 = a15 - a31;
  a37 = a37 + a31;
  a37 = a34 * a37;
  a33 = a33 - a37;
  res[0][18] = a33;
  a37 = arg[4][1];
  a36 = a37 + a36;
  a31 = a7 + a29;
  a31 = a36 - a31;
  a24 = a18 * a31;
  a26 = a26 * a9;
  a25 = a25 * a10;
  a26 = a26 + a25;
  a25 = a17 * a30;
  a25 = a16 + a25;
  a26 = a26 - a25;
  a34 = a34 * a26;
  a24 = a24 + a34;
  res[0][19] = a24;
  a34 = arg[4][31];
  a26 = arg[4][17];
  a25 = cd_vcos(a2);
  a38 = arg[4][19];
  a39 = a25 * a38;
  a3 = a2 + a3;
  a40 = cd_vcos(a3);
  a41 = arg[4][20];
  a42 = a40 * a41;
  a43 = a39 + a42;
  a44 = a26 + a43;
  a45 = arg[4][29];
  a46 = a28 * a45;
  a47 = arg[4][30];
  a48 = a8 * a47;
  a46 = a46 - a48;
  a48 = a6 + a46;
  a48 = a44 - a48;
  a49 = a34 * a48;
  a50 = arg[4][32];
  a2 = cd_vsin(a2);
  a51 = a38 * a2;
  a3 = cd_vsin(a3);
  a41 = a41 * a3;
  a52 = a51 + a41;
  a53 = a52 * a11;
  a41 = a41 * a12;
  a53 = a53 + a41;
  a45 = a8 * a45;
  a47 = a28 * a47;
  a45 = a45 + a47;
  a47 = a17 * a45;
  a47 = a15 - a47;
  a53 = a53 + a47;
  a53 = a50 * a53;
  a49 = a49 - a53;
  res[0][20] = a49;
  a53 = arg[4][18];
  a52 = a53 + a52;
  a47 = a7 + a45;
  a47 = a52 - a47;
  a41 = a34 * a47;
  a43 = a43 * a11;
  a42 = a42 * a12;
  a43 = a43 + a42;
  a42 = a17 * a46;
  a42 = a16 + a42;
  a43 = a43 - a42;
  a50 = a50 * a43;
  a41 = a41 + a50;
  res[0][21] = a41;
  a50 = arg[4][48];
  a43 = arg[4][34];
  a42 = cd_vcos(a4);
  a54 = arg[4][36];
  a55 = a42 * a54;
  a5 = a4 + a5;
  a56 = cd_vcos(a5);
  a57 = arg[4][37];
  a58 = a56 * a57;
  a59 = a55 + a58;
  a60 = a43 + a59;
  a61 = arg[4][46];
  a62 = a28 * a61;
  a63 = arg[4][47];
  a64 = a8 * a63;
  a62 = a62 - a64;
  a64 = a6 + a62;
  a64 = a60 - a64;
  a65 = a50 * a64;
  a66 = arg[4][49];
  a4 = cd_vsin(a4);
  a67 = a54 * a4;
  a5 = cd_vsin(a5);
  a57 = a57 * a5;
  a68 = a67 + a57;
  a69 = a68 * a13;
  a57 = a57 * a14;
  a69 = a69 + a57;
  a61 = a8 * a61;
  a63 = a28 * a63;
  a61 = a61 + a63;
  a63 = a17 * a61;
  a63 = a15 - a63;
  a69 = a69 + a63;
  a69 = a66 * a69;
  a65 = a65 - a69;
  res[0][22] = a65;
  a69 = arg[4][35];
  a68 = a69 + a68;
  a63 = a7 + a61;
  a63 = a68 - a63;
  a57 = a50 * a63;
  a59 = a59 * a13;
  a58 = a58 * a14;
  a59 = a59 + a58;
  a58 = a17 * a62;
  a58 = a16 + a58;
  a59 = a59 - a58;
  a66 = a66 * a59;
  a57 = a57 + a66;
  res[0][23] = a57;
  a66 = a46 - a30;
  a59 = a66 * a66;
  a58 = a45 - a29;
  a70 = a58 * a58;
  a59 = a59 + a70;
  a59 = cd_vsqrt(a59);
  a66 = a66 / a59;
  a70 = a66 * a66;
  a58 = a58 / a59;
  a59 = a58 * a58;
  a71 = a70 + a59;
  a71 = a71 + a70;
  a71 = a71 + a59;
  a59 = a66 / a71;
  a30 = a62 - a30;
  a70 = a30 * a30;
  a29 = a61 - a29;
  a72 = a29 * a29;
  a70 = a70 + a72;
  a70 = cd_vsqrt(a70);
  a30 = a30 / a70;
  a72 = a30 * a66;
  a29 = a29 / a70;
  a70 = a29 * a58;
  a72 = a72 + a70;
  a72 = a72 / a71;
  a70 = a72 * a66;
  a73 = a30 * a30;
  a74 = a29 * a29;
  a75 = a73 + a74;
  a75 = a75 + a73;
  a75 = a75 + a74;
  a74 = a72 * a72;
  a74 = a74 * a71;
  a75 = a75 - a74;
  a74 = a70 / a75;
  a62 = a62 - a46;
  a46 = a62 * a62;
  a61 = a61 - a45;
  a45 = a61 * a61;
  a46 = a46 + a45;
  a46 = cd_vsqrt(a46);
  a62 = a62 / a46;
  a45 = a62 * a30;
  a61 = a61 / a46;
  a46 = a61 * a29;
  a45 = a45 + a46;
  a46 = a62 * a66;
  a73 = a61 * a58;
  a46 = a46 + a73;
  a46 = a46 / a71;
  a73 = a46 * a72;
  a73 = a73 * a71;
  a45 = a45 + a73;
  a45 = a45 / a75;
  a66 = a46 * a66;
  a73 = a45 * a70;
  a73 = a66 + a73;
  a73 = a73 - a62;
  a76 = a62 * a62;
  a77 = a61 * a61;
  a78 = a76 + a77;
  a78 = a78 + a76;
  a78 = a78 + a77;
  a77 = a46 * a46;
  a77 = a77 * a71;
  a76 = a45 * a45;
  a76 = a76 * a75;
  a77 = a77 + a76;
  a78 = a78 - a77;
  a73 = a73 / a78;
  a77 = a45 * a73;
  a74 = a74 + a77;
  a77 = a72 * a74;
  a76 = a46 * a73;
  a77 = a77 + a76;
  a77 = a59 + a77;
  a77 = a77 * a49;
  a70 = a70 - a30;
  a76 = a70 / a75;
  a70 = a45 * a70;
  a66 = a66 + a70;
  a66 = a66 / a78;
  a70 = a45 * a66;
  a76 = a76 + a70;
  a70 = a72 * a76;
  a79 = a46 * a66;
  a70 = a70 + a79;
  a59 = a59 + a70;
  a59 = a59 * a33;
  a71 = a58 / a71;
  a70 = a72 * a58;
  a79 = a70 - a29;
  a80 = a79 / a75;
  a58 = a46 * a58;
  a79 = a45 * a79;
  a79 = a58 + a79;
  a79 = a79 / a78;
  a81 = a45 * a79;
  a80 = a80 + a81;
  a81 = a72 * a80;
  a82 = a46 * a79;
  a81 = a81 + a82;
  a81 = a71 + a81;
  a81 = a81 * a24;
  a59 = a59 + a81;
  a77 = a77 - a59;
  a59 = a70 / a75;
  a70 = a45 * a70;
  a58 = a58 + a70;
  a58 = a58 - a61;
  a58 = a58 / a78;
  a70 = a45 * a58;
  a59 = a59 + a70;
  a70 = a72 * a59;
  a81 = a46 * a58;
  a70 = a70 + a81;
  a71 = a71 + a70;
  a71 = a71 * a41;
  a77 = a77 + a71;
  a71 = a30 / a75;
  a30 = a45 * a30;
  a62 = a62 - a30;
  a62 = a62 / a78;
  a30 = a45 * a62;
  a71 = a71 - a30;
  a30 = a72 * a71;
  a70 = a46 * a62;
  a30 = a30 - a70;
  a30 = a30 * a65;
  a77 = a77 - a30;
  a75 = a29 / a75;
  a29 = a45 * a29;
  a61 = a61 - a29;
  a61 = a61 / a78;
  a45 = a45 * a61;
  a75 = a75 - a45;
  a72 = a72 * a75;
  a46 = a46 * a61;
  a72 = a72 - a46;
  a72 = a72 * a57;
  a77 = a77 - a72;
  res[0][24] = a77;
  a76 = a76 * a33;
  a80 = a80 * a24;
  a76 = a76 + a80;
  a74 = a74 * a49;
  a76 = a76 - a74;
  a59 = a59 * a41;
  a76 = a76 - a59;
  a71 = a71 * a65;
  a76 = a76 + a71;
  a75 = a75 * a57;
  a76 = a76 + a75;
  res[0][25] = a76;
  a73 = a73 * a49;
  a66 = a66 * a33;
  a79 = a79 * a24;
  a66 = a66 + a79;
  a73 = a73 - a66;
  a58 = a58 * a41;
  a73 = a73 + a58;
  a62 = a62 * a65;
  a73 = a73 + a62;
  a61 = a61 * a57;
  a73 = a73 + a61;
  res[0][26] = a73;
  a73 = cd_splat(0.5);
  a61 = arg[4][51];
  a57 = a73 * a61;
  a62 = a15 * a15;
  a65 = a16 * a16;
  a62 = a62 + a65;
  a57 = a57 * a62;
  a62 = arg[4][52];
  a62 = a73 * a62;
  a65 = a17 * a17;
  a62 = a62 * a65;
  a57 = a57 + a62;
  a62 = arg[4][53];
  a65 = a62 * a6;
  a58 = arg[4][54];
  a41 = a58 * a7;
  a65 = a65 + a41;
  a61 = a61 * a65;
  a57 = a57 - a61;
  a61 = arg[4][6];
  a65 = a9 * a9;
  a41 = a73 * a65;
  a61 = a61 * a41;
  a66 = arg[4][7];
  a79 = a66 * a41;
  a61 = a61 + a79;
  a79 = a10 * a10;
  a79 = a73 * a79;
  a24 = a66 * a79;
  a61 = a61 + a24;
  a9 = a9 * a10;
  a66 = a66 * a9;
  a61 = a61 + a66;
  a66 = a35 * a65;
  a10 = arg[4][11];
  a24 = arg[4][5];
  a33 = a23 * a24;
  a49 = a10 * a33;
  a76 = a66 * a49;
  a61 = a61 + a76;
  a76 = arg[4][10];
  a75 = a24 * a1;
  a71 = a76 * a75;
  a66 = a66 * a71;
  a61 = a61 + a66;
  a66 = arg[4][8];
  a59 = a66 * a66;
  a74 = arg[4][4];
  a80 = a20 * a20;
  a77 = a74 * a80;
  a72 = a59 * a77;
  a72 = a72 * a41;
  a61 = a61 + a72;
  a72 = arg[4][9];
  a46 = a72 * a72;
  a77 = a77 * a46;
  a77 = a77 * a41;
  a61 = a61 + a77;
  a77 = a0 * a0;
  a45 = a74 * a77;
  a59 = a59 * a45;
  a59 = a59 * a41;
  a61 = a61 + a59;
  a46 = a46 * a45;
  a46 = a46 * a41;
  a61 = a61 + a46;
  a21 = a21 * a21;
  a21 = a21 * a24;
  a80 = a80 * a21;
  a80 = a80 * a41;
  a61 = a61 + a80;
  a77 = a77 * a21;
  a77 = a77 * a41;
  a61 = a61 + a77;
  a75 = a10 * a75;
  a65 = a22 * a65;
  a77 = a75 * a65;
  a61 = a61 - a77;
  a75 = a22 * a75;
  a75 = a75 * a9;
  a61 = a61 - a75;
  a33 = a76 * a33;
  a65 = a33 * a65;
  a61 = a61 + a65;
  a33 = a22 * a33;
  a33 = a33 * a9;
  a61 = a61 + a33;
  a49 = a35 * a49;
  a49 = a49 * a9;
  a61 = a61 + a49;
  a71 = a35 * a71;
  a71 = a71 * a9;
  a61 = a61 + a71;
  a71 = a76 * a76;
  a49 = a23 * a23;
  a49 = a49 * a24;
  a33 = a71 * a49;
  a65 = a33 * a41;
  a61 = a61 + a65;
  a65 = a33 * a79;
  a61 = a61 + a65;
  a33 = a33 * a9;
  a61 = a61 + a33;
  a33 = a10 * a10;
  a49 = a49 * a33;
  a65 = a49 * a41;
  a61 = a61 + a65;
  a65 = a49 * a79;
  a61 = a61 + a65;
  a49 = a49 * a9;
  a61 = a61 + a49;
  a49 = a1 * a1;
  a49 = a24 * a49;
  a71 = a71 * a49;
  a65 = a71 * a41;
  a61 = a61 + a65;
  a65 = a71 * a79;
  a61 = a61 + a65;
  a71 = a71 * a9;
  a61 = a61 + a71;
  a33 = a33 * a49;
  a41 = a33 * a41;
  a61 = a61 + a41;
  a79 = a33 * a79;
  a61 = a61 + a79;
  a33 = a33 * a9;
  a61 = a61 + a33;
  a57 = a57 + a61;
  a61 = a72 * a62;
  a61 = a61 * a74;
  a61 = a61 * a0;
  a33 = a20 * a66;
  a33 = a33 * a62;
  a33 = a33 * a74;
  a20 = a20 * a72;
  a72 = a58 * a74;
  a20 = a20 * a72;
  a33 = a33 + a20;
  a20 = a62 * a24;
  a9 = a76 * a20;
  a9 = a23 * a9;
  a33 = a33 + a9;
  a9 = a58 * a24;
  a79 = a10 * a9;
  a23 = a23 * a79;
  a33 = a33 + a23;
  a61 = a61 - a33;
  a10 = a10 * a62;
  a10 = a10 * a24;
  a10 = a10 * a1;
  a61 = a61 + a10;
  a19 = a19 * a62;
  a10 = a74 * a19;
  a61 = a61 - a10;
  a37 = a37 * a58;
  a74 = a74 * a37;
  a61 = a61 - a74;
  a19 = a24 * a19;
  a61 = a61 - a19;
  a24 = a24 * a37;
  a61 = a61 - a24;
  a66 = a66 * a72;
  a0 = a0 * a66;
  a61 = a61 - a0;
  a76 = a76 * a9;
  a1 = a1 * a76;
  a61 = a61 - a1;
  a22 = a22 * a20;
  a61 = a61 - a22;
  a35 = a35 * a9;
  a61 = a61 - a35;
  a57 = a57 + a61;
  a18 = a73 * a18;
  a32 = a32 * a32;
  a31 = a31 * a31;
  a32 = a32 + a31;
  a18 = a18 * a32;
  a57 = a57 + a18;
  a18 = arg[4][23];
  a32 = a11 * a11;
  a31 = a73 * a32;
  a18 = a18 * a31;
  a61 = arg[4][24];
  a35 = a61 * a31;
  a18 = a18 + a35;
  a35 = a12 * a12;
  a35 = a73 * a35;
  a9 = a61 * a35;
  a18 = a18 + a9;
  a11 = a11 * a12;
  a61 = a61 * a11;
  a18 = a18 + a61;
  a61 = a51 * a32;
  a12 = arg[4][28];
  a9 = arg[4][22];
  a22 = a40 * a9;
  a20 = a12 * a22;
  a1 = a61 * a20;
  a18 = a18 + a1;
  a1 = arg[4][27];
  a76 = a9 * a3;
  a0 = a1 * a76;
  a61 = a61 * a0;
  a18 = a18 + a61;
  a61 = arg[4][25];
  a66 = a61 * a61;
  a72 = arg[4][21];
  a24 = a25 * a25;
  a37 = a72 * a24;
  a19 = a66 * a37;
  a19 = a19 * a31;
  a18 = a18 + a19;
  a19 = arg[4][26];
  a74 = a19 * a19;
  a37 = a37 * a74;
  a37 = a37 * a31;
  a18 = a18 + a37;
  a37 = a2 * a2;
  a10 = a72 * a37;
  a66 = a66 * a10;
  a66 = a66 * a31;
  a18 = a18 + a66;
  a74 = a74 * a10;
  a74 = a74 * a31;
  a18 = a18 + a74;
  a38 = a38 * a38;
  a38 = a38 * a9;
  a24 = a24 * a38;
  a24 = a24 * a31;
  a18 = a18 + a24;
  a37 = a37 * a38;
  a37 = a37 * a31;
  a18 = a18 + a37;
  a76 = a12 * a76;
  a32 = a39 * a32;
  a37 = a76 * a32;
  a18 = a18 - a37;
  a76 = a39 * a76;
  a76 = a76 * a11;
  a18 = a18 - a76;
  a22 = a1 * a22;
  a32 = a22 * a32;
  a18 = a18 + a32;
  a22 = a39 * a22;
  a22 = a22 * a11;
  a18 = a18 + a22;
  a20 = a51 * a20;
  a20 = a20 * a11;
  a18 = a18 + a20;
  a0 = a51 * a0;
  a0 = a0 * a11;
  a18 = a18 + a0;
  a0 = a1 * a1;
  a20 = a40 * a40;
  a20 = a20 * a9;
  a22 = a0 * a20;
  a32 = a22 * a31;
  a18 = a18 + a32;
  a32 = a22 * a35;
  a18 = a18 + a32;
  a22 = a22 * a11;
  a18 = a18 + a22;
  a22 = a12 * a12;
  a20 = a20 * a22;
  a32 = a20 * a31;
  a18 = a18 + a32;
  a32 = a20 * a35;
  a18 = a18 + a32;
  a20 = a20 * a11;
  a18 = a18 + a20;
  a20 = a3 * a3;
  a20 = a9 * a20;
  a0 = a0 * a20;
  a32 = a0 * a31;
  a18 = a18 + a32;
  a32 = a0 * a35;
  a18 = a18 + a32;
  a0 = a0 * a11;
  a18 = a18 + a0;
  a22 = a22 * a20;
  a31 = a22 * a31;
  a18 = a18 + a31;
  a35 = a22 * a35;
  a18 = a18 + a35;
  a22 = a22 * a11;
  a18 = a18 + a22;
  a57 = a57 + a18;
  a18 = a19 * a62;
  a18 = a18 * a72;
  a18 = a18 * a2;
  a22 = a25 * a61;
  a22 = a22 * a62;
  a22 = a22 * a72;
  a25 = a25 * a19;
  a19 = a58 * a72;
  a25 = a25 * a19;
  a22 = a22 + a25;
  a25 = a62 * a9;
  a11 = a1 * a25;
  a11 = a40 * a11;
  a22 = a22 + a11;
  a11 = a58 * a9;
  a35 = a12 * a11;
  a40 = a40 * a35;
  a22 = a22 + a40;
  a18 = a18 - a22;
  a12 = a12 * a62;
  a12 = a12 * a9;
  a12 = a12 * a3;
  a18 = a18 + a12;
  a26 = a26 * a62;
  a12 = a72 * a26;
  a18 = a18 - a12;
  a53 = a53 * a58;
  a72 = a72 * a53;
  a18 = a18 - a72;
  a26 = a9 * a26;
  a18 = a18 - a26;
  a9 = a9 * a53;
  a18 = a18 - a9;
  a61 = a61 * a19;
  a2 = a2 * a61;
  a18 = a18 - a2;
  a1 = a1 * a11;
  a3 = a3 * a1;
  a18 = a18 - a3;
  a39 = a39 * a25;
  a18 = a18 - a39;
  a51 = a51 * a11;
  a18 = a18 - a51;
  a57 = a57 + a18;
  a34 = a73 * a34;
  a48 = a48 * a48;
  a47 = a47 * a47;
  a48 = a48 + a47;
  a34 = a34 * a48;
  a57 = a57 + a34;
  a34 = arg[4][40];
  a48 = a13 * a13;
  a47 = a73 * a48;
  a34 = a34 * a47;
  a18 = arg[4][41];
  a51 = a18 * a47;
  a34 = a34 + a51;
  a51 = a14 * a14;
  a51 = a73 * a51;
  a11 = a18 * a51;
  a34 = a34 + a11;
  a13 = a13 * a14;
  a18 = a18 * a13;
  a34 = a34 + a18;
  a18 = a67 * a48;
  a14 = arg[4][45];
  a11 = arg[4][39];
  a39 = a56 * a11;
  a25 = a14 * a39;
  a3 = a18 * a25;
  a34 = a34 + a3;
  a3 = arg[4][44];
  a1 = a11 * a5;
  a2 = a3 * a1;
  a18 = a18 * a2;
  a34 = a34 + a18;
  a18 = arg[4][42];
  a61 = a18 * a18;
  a19 = arg[4][38];
  a9 = a42 * a42;
  a53 = a19 * a9;
  a26 = a61 * a53;
  a26 = a26 * a47;
  a34 = a34 + a26;
  a26 = arg[4][43];
  a72 = a26 * a26;
  a53 = a53 * a72;
  a53 = a53 * a47;
  a34 = a34 + a53;
  a53 = a4 * a4;
  a12 = a19 * a53;
  a61 = a61 * a12;
  a61 = a61 * a47;
  a34 = a34 + a61;
  a72 = a72 * a12;
  a72 = a72 * a47;
  a34 = a34 + a72;
  a54 = a54 * a54;
  a54 = a54 * a11;
  a9 = a9 * a54;
  a9 = a9 * a47;
  a34 = a34 + a9;
  a53 = a53 * a54;
  a53 = a53 * a47;
  a34 = a34 + a53;
  a1 = a14 * a1;
  a48 = a55 * a48;
  a53 = a1 * a48;
  a34 = a34 - a53;
  a1 = a55 * a1;
  a1 = a1 * a13;
  a34 = a34 - a1;
  a39 = a3 * a39;
  a48 = a39 * a48;
  a34 = a34 + a48;
  a39 = a55 * a39;
  a39 = a39 * a13;
  a34 = a34 + a39;
  a25 = a67 * a25;
  a25 = a25 * a13;
  a34 = a34 + a25;
  a2 = a67 * a2;
  a2 = a2 * a13;
  a34 = a34 + a2;
  a2 = a3 * a3;
  a25 = a56 * a56;
  a25 = a25 * a11;
  a39 = a2 * a25;
  a48 = a39 * a47;
  a34 = a34 + a48;
  a48 = a39 * a51;
  a34 = a34 + a48;
  a39 = a39 * a13;
  a34 = a34 + a39;
  a39 = a14 * a14;
  a25 = a25 * a39;
  a48 = a25 * a47;
  a34 = a34 + a48;
  a48 = a25 * a51;
  a34 = a34 + a48;
  a25 = a25 * a13;
  a34 = a34 + a25;
  a25 = a5 * a5;
  a25 = a11 * a25;
  a2 = a2 * a25;
  a48 = a2 * a47;
  a34 = a34 + a48;
  a48 = a2 * a51;
  a34 = a34 + a48;
  a2 = a2 * a13;
  a34 = a34 + a2;
  a39 = a39 * a25;
  a47 = a39 * a47;
  a34 = a34 + a47;
  a51 = a39 * a51;
  a34 = a34 + a51;
  a39 = a39 * a13;
  a34 = a34 + a39;
  a57 = a57 + a34;
  a34 = a26 * a62;
  a34 = a34 * a19;
  a34 = a34 * a4;
  a39 = a42 * a18;
  a39 = a39 * a62;
  a39 = a39 * a19;
  a42 = a42 * a26;
  a26 = a58 * a19;
  a42 = a42 * a26;
  a39 = a39 + a42;
  a42 = a62 * a11;
  a13 = a3 * a42;
  a13 = a56 * a13;
  a39 = a39 + a13;
  a13 = a58 * a11;
  a51 = a14 * a13;
  a56 = a56 * a51;
  a39 = a39 + a56;
  a34 = a34 - a39;
  a14 = a14 * a62;
  a14 = a14 * a11;
  a14 = a14 * a5;
  a34 = a34 + a14;
  a43 = a43 * a62;
  a62 = a19 * a43;
  a34 = a34 - a62;
  a69 = a69 * a58;
  a19 = a19 * a69;
  a34 = a34 - a19;
  a43 = a11 * a43;
  a34 = a34 - a43;
  a11 = a11 * a69;
  a34 = a34 - a11;
  a18 = a18 * a26;
  a4 = a4 * a18;
  a34 = a34 - a4;
  a3 = a3 * a13;
  a5 = a5 * a3;
  a34 = a34 - a5;
  a55 = a55 * a42;
  a34 = a34 - a55;
  a67 = a67 * a13;
  a34 = a34 - a67;
  a57 = a57 + a34;
  a73 = a73 * a50;
  a64 = a64 * a64;
  a63 = a63 * a63;
  a64 = a64 + a63;
  a73 = a73 * a64;
  a57 = a57 + a73;
  res[0][27] = a57;
  a57 = cd_splat(0.0);
  res[0][28] = a57;
  res[0][29] = a27;
  res[0][30] = a36;
  res[0][31] = a44;
  res[0][32] = a52;
  res[0][33] = a60;
  res[0][34] = a68;
  a68 = arg[5][0];
  a60 = arg[5][4];
  a52 = a28 * a60;
  a44 = arg[5][5];
  a36 = a8 * a44;
  a52 = a52 - a36;
  a6 = a6 + a52;
  a36 = arg[5][2];
  a36 = a6 - a36;
  a36 = a68 * a36;
  a27 = arg[5][1];
  a8 = a8 * a60;
  a28 = a28 * a44;
  a8 = a8 + a28;
  a7 = a7 + a8;
  a28 = arg[5][3];
  a28 = a7 - a28;
  a28 = a27 * a28;
  a36 = a36 + a28;
  a28 = -a36;
  a44 = cd_b2d(a57 < a28);
  a60 = arg[5][6];
  a60 = a60 * a36;
  a36 = arg[5][7];
  a8 = a17 * a8;
  a15 = a15 - a8;
  a15 = a68 * a15;
  a17 = a17 * a52;
  a16 = a16 + a17;
  a16 = a27 * a16;
  a15 = a15 + a16;
  a36 = a36 * a15;
  a60 = a60 + a36;
  a60 = -a60;
  a57 = cd_vfmax(a57, a60);
  a68 = a57 * a68;
  a68 = cd_vif0(a44, a68);
  res[0][35] = a68;
  a57 = a57 * a27;
  a44 = cd_vif0(a44, a57);
  res[0][36] = a44;
  res[0][37] = a6;
  res[0][38] = a7;
  res[0][39] = a28;
}
/* Lane kernels of three_arm_control_batch.c (linked into the same library). */
void three_arm_path_v(const cdv* const* arg, cdv* const* res);
void three_arm_wall_v(const cdv* const* arg, cdv* const* res);
void three_arm_mic_v(const cdv* const* arg, cdv* const* res);
void three_arm_aoc_v(const cdv* const* arg, cdv* const* res);
void three_arm_oic_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of three_arm_FFF, scalar and batch (template derive/templates/run_common.c).
 * ------------------------------------------------------------------------------------------- */
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define three_arm_FFF_NA 3
#define three_arm_FFF_NQ 9
#define three_arm_FFF_NZ 9
#define three_arm_FFF_NY (2 * 9)
#define three_arm_FFF_NL 3
#define three_arm_FFF_NP 55

static const int three_arm_FFF_rigid[3] = {0, 0, 0};

/* Status of a recovered state: 3 a rigid grasp point out of reach (s2 NaN), 2 a rigid arm within
 * sing_tol of its elbow singularity, 1 a non-finite coordinate, 0 fine; *bad = the arm. */
static long long three_arm_FFF_check_state(const casadi_real* q, const casadi_real* qd, const casadi_real* s2,
                                   casadi_real sing_tol, long long* bad)
{
  int i;
  for (i = 0; i < 3; ++i) {
    if (three_arm_FFF_rigid[i]) {
      if (s2[i] != s2[i]) { *bad = i; return 3; }
      if (fabs(s2[i]) < sing_tol) { *bad = i; return 2; }
    }
  }
  for (i = 0; i < 9; ++i)
    if (!isfinite(q[i]) || !isfinite(qd[i])) return 1;
  return 0;
}

/* A step that turned NaN: an RK4 stage left the workspace or met a singularity inside the step.
 * Blame the rigid arm nearest its elbow singularity if it is near one (|s2| < 0.05): status 2;
 * else status 1. */
static long long three_arm_FFF_blame_divergence(const casadi_real* s2, long long* bad)
{
  casadi_real best = 0.05;
  long long status = 1;
  int i;
  for (i = 0; i < 3; ++i)
    if (three_arm_FFF_rigid[i] && fabs(s2[i]) < best) { best = fabs(s2[i]); *bad = i; status = 2; }
  return status;
}

/* Summary metrics (manifest "metric_names", definitions: coopdyn.metrics) accumulated over the
 * record rows of a controlled run; mpar = (settle, tail, t_end, t_inflection) in s. */
typedef struct {
  casadi_real pe_max, pe_sq, phi_max, y_late, phi_late, ee_max, ee_sq, fc_max, fc_late, t_on;
  casadi_real ie_max, ie_sq, ie_t, ieq_max, infl, fg_max, tau_max, res_max, v_late, w_late, e_max, e_last, phi_sq;
  casadi_real tau_arm[3];
  long long n, late, after, ieq_n, infl_n;
} three_arm_FFF_acc;

static void three_arm_FFF_acc_init(three_arm_FFF_acc* a)
{
  memset(a, 0, sizeof *a);
  a->t_on = NAN; a->ie_max = -1; a->ie_t = NAN; a->infl = -1; a->e_max = -INFINITY; a->e_last = NAN;
}

/* one record row (layout: manifest "record_layout") at time t */
static void three_arm_FFF_acc_row(three_arm_FFF_acc* a, const casadi_real* row0, casadi_real t, const casadi_real* mpar)
{
  enum { NA = 3, NQ = 9, NL = 3 };
  const casadi_real *mq = row0, *mf = row0 + 2 * NQ, *mt = mf + 2 * NA, *mres = mt + NL + 1;
  const casadi_real *mee = mres + 1, *mfc = mee + 2 * NA, *mpen = mfc + 4;
  const casadi_real *pose_des = row0 + 40, *ee_des = pose_des + 9, *t_des = ee_des + 2 * NA;
  const casadi_real *tau = t_des + 2 * NL + 2 * NA, *mqd = row0 + NQ, *vel_des = pose_des + 3, energy = mt[NL];
  casadi_real ex = pose_des[0] - mq[NQ - 3], ey = pose_des[1] - mq[NQ - 2], ephi = pose_des[2] - mq[NQ - 1];
  casadi_real pe = sqrt(ex * ex + ey * ey), fc = sqrt(mfc[0] * mfc[0] + mfc[1] * mfc[1]);
  int late = t >= mpar[2] - mpar[1], after = t >= mpar[0], i, j;
  ++a->n;
  if (pe > a->pe_max) a->pe_max = pe;
  a->pe_sq += pe * pe;
  if (fabs(ephi) > a->phi_max) a->phi_max = fabs(ephi);
  a->phi_sq += ephi * ephi;
  if (fc > a->fc_max) a->fc_max = fc;
  if (late) {
    casadi_real dvx = vel_des[0] - mqd[NQ - 3], dvy = vel_des[1] - mqd[NQ - 2], dv = sqrt(dvx * dvx + dvy * dvy);
    casadi_real dw = fabs(vel_des[2] - mqd[NQ - 1]);
    ++a->late; a->y_late += ey; a->phi_late += ephi; a->fc_late += fc;
    if (dv > a->v_late) a->v_late = dv;
    if (dw > a->w_late) a->w_late = dw;
  }
  if (energy > a->e_max) a->e_max = energy;
  a->e_last = energy;
  for (i = 0; i < NA; ++i) {
    casadi_real dx = ee_des[2 * i] - mee[2 * i], dy = ee_des[2 * i + 1] - mee[2 * i + 1];
    casadi_real e = sqrt(dx * dx + dy * dy), g = sqrt(mf[2 * i] * mf[2 * i] + mf[2 * i + 1] * mf[2 * i + 1]);
    if (e > a->ee_max) a->ee_max = e;
    a->ee_sq += e * e;
    if (g > a->fg_max) a->fg_max = g;
  }
  if (*mpen > 0 && a->t_on != a->t_on) a->t_on = t;
  if (after) {
    casadi_real ie = 0;
    int quiet = !(a->t_on == a->t_on && t >= a->t_on && t < a->t_on + 0.1);
    ++a->after;
    for (j = 0; j < NL; ++j) {
      casadi_real e = fabs(mt[j] - t_des[j]);
      if (e > ie) ie = e;
      a->ie_sq += e * e;
    }
    if (ie > a->ie_max) { a->ie_max = ie; a->ie_t = t; }  /* the first time of the largest error */
    if (quiet) { ++a->ieq_n; if (ie > a->ieq_max) a->ieq_max = ie; }
  }
  if (fabs(t - (mpar[3])) <= 2.0) { ++a->infl_n; if (pe > a->infl) a->infl = pe; }
  for (i = 0; i < 2 * NA; ++i) {
    if (fabs(tau[i]) > a->tau_max) a->tau_max = fabs(tau[i]);
    if (fabs(tau[i]) > a->tau_arm[i / 2]) a->tau_arm[i / 2] = fabs(tau[i]);
  }
  if (*mres > a->res_max) a->res_max = *mres;
}

static void three_arm_FFF_acc_finish(const three_arm_FFF_acc* a, const casadi_real* sat_time, casadi_real* metrics)
{
  enum { NA = 3, NL = 3 };
  casadi_real deg = 180.0 / M_PI, st = 0;
  int i;
  for (i = 0; i < 2 * NA; ++i) if (sat_time[i] > st) st = sat_time[i];
  metrics[0] = a->pe_max; metrics[1] = a->n ? sqrt(a->pe_sq / a->n) : NAN; metrics[2] = deg * a->phi_max;
  metrics[3] = a->late ? a->y_late / a->late : NAN; metrics[4] = a->late ? deg * a->phi_late / a->late : NAN;
  metrics[5] = a->ee_max; metrics[6] = a->n ? sqrt(a->ee_sq / (a->n * NA)) : NAN;
  metrics[7] = a->fc_max; metrics[8] = a->late ? a->fc_late / a->late : NAN; metrics[9] = a->t_on;
  metrics[10] = a->after ? a->ie_max : 0.0; metrics[11] = a->after ? sqrt(a->ie_sq / (a->after * NL)) : 0.0;
  metrics[12] = a->ie_t; metrics[13] = a->ieq_max; metrics[14] = a->infl_n ? a->infl : NAN; metrics[15] = a->fg_max;
  metrics[16] = a->tau_max; metrics[17] = st; metrics[18] = a->res_max;
  metrics[19] = a->late ? a->v_late : NAN; metrics[20] = a->late ? deg * a->w_late : NAN;
  metrics[21] = a->n ? a->e_max : NAN; metrics[22] = a->e_last; metrics[23] = a->n ? deg * sqrt(a->phi_sq / a->n) : NAN;
  for (i = 0; i < NA; ++i) {
    metrics[24 + i] = a->tau_arm[i];
    metrics[24 + NA + i] = sat_time[2 * i] > sat_time[2 * i + 1] ? sat_time[2 * i] : sat_time[2 * i + 1];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of three_arm_FFF with the mic law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what three_arm_FFF_mic_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as three_arm_FFF_mic_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int three_arm_FFF_mic_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 3, NQ = 9, NY = 2 * 9, NL = 3, NREC = 79, NPLANT = 40,
         NP = 55, NCP = 15, NPP = 7, NWP = 8, NMET = 30 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[2 * NA], q[NQ], qd[NQ], s2[NA], tau[2 * NA], tau_cmd[2 * NA];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[2 * NA];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[2 * NA], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[2 * NA][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    three_arm_FFF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      three_arm_FFF_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < 2 * NA; ++i) {
        qref[i][l] = qref0[m * 2 * NA + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * 2 * NA + i] = 0;
      }
      for (i = 0; i < NL; ++i) t_int[i][l] = 0;
      for (i = 0; i < NP; ++i) P[i][l] = p[m * NP + i];
      for (i = 0; i < NCP; ++i) CP[i][l] = cp[m * NCP + i];
      for (i = 0; i < NPP; ++i) PP[i][l] = pp[m * NPP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = w_ext[m * 3 + i];
      any_meas |= measure[m] != 0;
    }
#define three_arm_FFF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) three_arm_FFF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; three_arm_FFF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = three_arm_FFF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) three_arm_FFF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          three_arm_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          three_arm_FFF_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < 2 * NA; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < 2 * NA; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          three_arm_mic_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; three_arm_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < 2 * NA; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { three_arm_FFF_FINISH(l, 1, -1); continue; }
          for (i = 0; i < 2 * NA; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * 2 * NA + i];
            sat[i][l] = (c > tm || c < -tm) ? 1.0 : 0.0;
            any_sat |= sat[i][l] > 0;
            tau[i][l] = c > tm ? tm : (c < -tm ? -tm : c);
          }
          if (measure[m] && !any_sat) for (i = 0; i < NL; ++i) t_int[i][l] += t_err[i][l] * t_ctrl;
        }
        if (!n_active) break;
      }
      rec_now = k % every == 0 || k == n_steps;
      met_now = metrics && (k % n_sub == 0 || k == n_steps);
      if (rec_now || met_now) {
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; three_arm_FFF_crecord_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          casadi_real *rw, *rw0;
          if (!active[l]) continue;
          rw = rw0 = rec && rec_now ? rec + (m * rec_rows + r[l]) * NREC : rowbuf;
          for (i = 0; i < NPLANT; ++i) *rw++ = row[i][l];
          for (i = 0; i < 3; ++i) *rw++ = pose_des[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_v[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_a[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = ee_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = t_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = measure[m] ? t_meas[i][l] : NAN;
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = sat[i][l];
          if (rec_now) {
            if (rec) rec_t[m * rec_rows + r[l]] = t;
            ++r[l];
          }
          if (met_now) three_arm_FFF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) three_arm_FFF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; three_arm_FFF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = three_arm_FFF_blame_divergence(s2l, &bad);
          three_arm_FFF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef three_arm_FFF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of three_arm_FFF with the aoc law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what three_arm_FFF_aoc_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as three_arm_FFF_aoc_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int three_arm_FFF_aoc_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 3, NQ = 9, NY = 2 * 9, NL = 3, NREC = 79, NPLANT = 40,
         NP = 55, NCP = 15, NPP = 7, NWP = 8, NMET = 30 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[2 * NA], q[NQ], qd[NQ], s2[NA], tau[2 * NA], tau_cmd[2 * NA];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[2 * NA];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[2 * NA], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[2 * NA][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    three_arm_FFF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      three_arm_FFF_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < 2 * NA; ++i) {
        qref[i][l] = qref0[m * 2 * NA + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * 2 * NA + i] = 0;
      }
      for (i = 0; i < NL; ++i) t_int[i][l] = 0;
      for (i = 0; i < NP; ++i) P[i][l] = p[m * NP + i];
      for (i = 0; i < NCP; ++i) CP[i][l] = cp[m * NCP + i];
      for (i = 0; i < NPP; ++i) PP[i][l] = pp[m * NPP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = w_ext[m * 3 + i];
      any_meas |= measure[m] != 0;
    }
#define three_arm_FFF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) three_arm_FFF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; three_arm_FFF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = three_arm_FFF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) three_arm_FFF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          three_arm_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          three_arm_FFF_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < 2 * NA; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < 2 * NA; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          three_arm_aoc_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; three_arm_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < 2 * NA; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { three_arm_FFF_FINISH(l, 1, -1); continue; }
          for (i = 0; i < 2 * NA; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * 2 * NA + i];
            sat[i][l] = (c > tm || c < -tm) ? 1.0 : 0.0;
            any_sat |= sat[i][l] > 0;
            tau[i][l] = c > tm ? tm : (c < -tm ? -tm : c);
          }
          if (measure[m] && !any_sat) for (i = 0; i < NL; ++i) t_int[i][l] += t_err[i][l] * t_ctrl;
        }
        if (!n_active) break;
      }
      rec_now = k % every == 0 || k == n_steps;
      met_now = metrics && (k % n_sub == 0 || k == n_steps);
      if (rec_now || met_now) {
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; three_arm_FFF_crecord_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          casadi_real *rw, *rw0;
          if (!active[l]) continue;
          rw = rw0 = rec && rec_now ? rec + (m * rec_rows + r[l]) * NREC : rowbuf;
          for (i = 0; i < NPLANT; ++i) *rw++ = row[i][l];
          for (i = 0; i < 3; ++i) *rw++ = pose_des[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_v[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_a[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = ee_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = t_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = measure[m] ? t_meas[i][l] : NAN;
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = sat[i][l];
          if (rec_now) {
            if (rec) rec_t[m * rec_rows + r[l]] = t;
            ++r[l];
          }
          if (met_now) three_arm_FFF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) three_arm_FFF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; three_arm_FFF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = three_arm_FFF_blame_divergence(s2l, &bad);
          three_arm_FFF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef three_arm_FFF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of three_arm_FFF with the oic law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what three_arm_FFF_oic_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as three_arm_FFF_oic_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int three_arm_FFF_oic_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 3, NQ = 9, NY = 2 * 9, NL = 3, NREC = 79, NPLANT = 40,
         NP = 55, NCP = 15, NPP = 7, NWP = 8, NMET = 30 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[2 * NA], q[NQ], qd[NQ], s2[NA], tau[2 * NA], tau_cmd[2 * NA];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[2 * NA];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[2 * NA], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[2 * NA][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    three_arm_FFF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      three_arm_FFF_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < 2 * NA; ++i) {
        qref[i][l] = qref0[m * 2 * NA + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * 2 * NA + i] = 0;
      }
      for (i = 0; i < NL; ++i) t_int[i][l] = 0;
      for (i = 0; i < NP; ++i) P[i][l] = p[m * NP + i];
      for (i = 0; i < NCP; ++i) CP[i][l] = cp[m * NCP + i];
      for (i = 0; i < NPP; ++i) PP[i][l] = pp[m * NPP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = w_ext[m * 3 + i];
      any_meas |= measure[m] != 0;
    }
#define three_arm_FFF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) three_arm_FFF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; three_arm_FFF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = three_arm_FFF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) three_arm_FFF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          three_arm_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          three_arm_FFF_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < 2 * NA; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < 2 * NA; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          three_arm_oic_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; three_arm_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < 2 * NA; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { three_arm_FFF_FINISH(l, 1, -1); continue; }
          for (i = 0; i < 2 * NA; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * 2 * NA + i];
            sat[i][l] = (c > tm || c < -tm) ? 1.0 : 0.0;
            any_sat |= sat[i][l] > 0;
            tau[i][l] = c > tm ? tm : (c < -tm ? -tm : c);
          }
          if (measure[m] && !any_sat) for (i = 0; i < NL; ++i) t_int[i][l] += t_err[i][l] * t_ctrl;
        }
        if (!n_active) break;
      }
      rec_now = k % every == 0 || k == n_steps;
      met_now = metrics && (k % n_sub == 0 || k == n_steps);
      if (rec_now || met_now) {
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; three_arm_FFF_crecord_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          casadi_real *rw, *rw0;
          if (!active[l]) continue;
          rw = rw0 = rec && rec_now ? rec + (m * rec_rows + r[l]) * NREC : rowbuf;
          for (i = 0; i < NPLANT; ++i) *rw++ = row[i][l];
          for (i = 0; i < 3; ++i) *rw++ = pose_des[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_v[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_a[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = ee_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = t_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = measure[m] ? t_meas[i][l] : NAN;
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = sat[i][l];
          if (rec_now) {
            if (rec) rec_t[m * rec_rows + r[l]] = t;
            ++r[l];
          }
          if (met_now) three_arm_FFF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) three_arm_FFF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; three_arm_FFF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = three_arm_FFF_blame_divergence(s2l, &bad);
          three_arm_FFF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef three_arm_FFF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper context of three_arm_FFF (template derive/templates/stepper.h; coopdyn.Stepper mirrors it as a
 * ctypes.Structure, field for field). All arrays are member-major, owned by the caller (numpy):
 * n_mem members, each with NY = 18 minimal-state values, NR = 6 reference angles,
 * NQ = 9 coordinates, NS = 3 elbow sines, NT = 6 torques, 3 wrench values,
 * NP = 55 plant parameters and NWP = 8 wall parameters.
 * status[m]: 0 running; else frozen with 1 non-finite state, 2 elbow singularity, 3 grasp out of
 * reach (as three_arm_FFF_simulate), 5 non-finite commanded torque; bad[m] = the arm (0-based, -1 none);
 * k[m] = RK4 steps taken; t[m] = k[m] * dt.
 * ------------------------------------------------------------------------------------------- */
typedef struct {
  long long n_mem, n_sub, clip;
  casadi_real dt, sing_tol;
  casadi_real *t, *y, *qref, *q, *qd, *s2, *tau_in, *tau, *tau_max, *w_ext, *p, *wp;
  long long *status, *bad, *k;
} three_arm_FFF_stepper_t;

CASADI_SYMBOL_EXPORT long long three_arm_FFF_stepper_sizes(long long* out)
{
  out[0] = sizeof(three_arm_FFF_stepper_t); out[1] = 18; out[2] = 6; out[3] = 9; out[4] = 3;
  out[5] = 6; out[6] = 55; out[7] = 8; out[8] = 42; out[9] = 40;
  return 10;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper of three_arm_FFF over SIMD lanes (template derive/templates/stepper_batch.c): CD_LANES members
 * at a time through the lane kernels, each doing exactly what three_arm_FFF_stepper_step (stepper.c) does
 * for it, so a batch member equals a single stepper bit for bit. Spare lanes of the last block
 * repeat a member; frozen members ride along in their lanes and nothing of theirs is written.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT long long three_arm_FFF_stepper_init_v(three_arm_FFF_stepper_t* c)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NQ = 9, NS = 3, NP = 55 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv y[NY], qref[NR], q[NQ], qd[NQ], s2[NS], P[NP];
    long long mem[W];
    int l, i;
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      mem[l] = m;
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NR; ++i) qref[i][l] = c->qref[m * NR + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
    }
    { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; three_arm_FFF_state_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = mem[l], bad = -1, st;
      casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
      for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
      for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
      st = three_arm_FFF_check_state(ql, qdl, s2l, c->sing_tol, &bad);
      c->status[m] = st; c->bad[m] = bad; c->k[m] = 0; c->t[m] = 0;
      if (st) ++n_failed;
      else for (i = 0; i < NR; ++i) c->qref[m * NR + i] = ql[i];
    }
  }
  return n_failed;
}

CASADI_SYMBOL_EXPORT long long three_arm_FFF_stepper_step_v(three_arm_FFF_stepper_t* c, casadi_real* rec, long long advance)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NQ = 9, NS = 3, NT = 6, NP = 55,
         NWP = 8 };
  long long m0, n_failed = 0;
  (void)rec;  /* the outputs row has no lane kernel: coopdyn records single members only */
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[NR], q[NQ], qd[NQ], s2[NS], tau[NT], P[NP], WP[NWP], WX[3];
    cdv dtv = cd_splat(c->dt);
    long long mem[W], st[W], bad[W], s;
    int active[W], ran[W], n_active = 0, l, i;
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      const casadi_real *tin = c->tau_in + m * NT, *tm = c->tau_max + m * NT;
      int finite = 1;
      mem[l] = m; st[l] = 0; bad[l] = -1;
      active[l] = m0 + l < c->n_mem && !c->status[m];
      if (m0 + l < c->n_mem && c->status[m]) ++n_failed;
      for (i = 0; i < NT; ++i) {
        casadi_real v = tin[i];
        if (!isfinite(v)) finite = 0;
        tau[i][l] = !c->clip ? v : (v > tm[i] ? tm[i] : (v < -tm[i] ? -tm[i] : v));
      }
      if (active[l] && !finite) { c->status[m] = 5; c->bad[m] = -1; ++n_failed; active[l] = 0; }
      if (active[l]) {
        ++n_active;
        for (i = 0; i < NT; ++i) c->tau[m * NT + i] = tau[i][l];
      }
      ran[l] = active[l];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NR; ++i) qref[i][l] = c->qref[m * NR + i];
      for (i = 0; i < NS; ++i) s2[i][l] = c->s2[m * NS + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
    }
    if (!n_active || !advance) continue;
    for (s = 0; s < c->n_sub && n_active; ++s) {
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; three_arm_FFF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NS];
          for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
          st[l] = three_arm_FFF_blame_divergence(s2l, &bad[l]);
          active[l] = 0; --n_active;
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
          c->k[mem[l]] += 1;
        }
      }
      if (!n_active) break;
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; three_arm_FFF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        long long m = mem[l];
        casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
        st[l] = three_arm_FFF_check_state(ql, qdl, s2l, c->sing_tol, &bad[l]);
        if (st[l]) { active[l] = 0; --n_active; }
        else for (i = 0; i < NR; ++i) qref[i][l] = q[i][l];
      }
    }
    for (l = 0; l < W; ++l) {
      long long m = mem[l];
      if (!ran[l]) continue;
      for (i = 0; i < NY; ++i) c->y[m * NY + i] = y[i][l];
      for (i = 0; i < NR; ++i) c->qref[m * NR + i] = qref[i][l];
      c->t[m] = (casadi_real)c->k[m] * c->dt;
      if (st[l]) { c->status[m] = st[l]; c->bad[m] = bad[l]; ++n_failed; }
    }
  }
  return n_failed;
}

/* As three_arm_FFF_stepper_observe, over lanes. */
CASADI_SYMBOL_EXPORT void three_arm_FFF_stepper_observe_v(three_arm_FFF_stepper_t* c, casadi_real* rows)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NT = 6, NP = 55, NWP = 8, NROW = 40 };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv y[NY], qref[NR], tau[NT], P[NP], WP[NWP], WX[3], row[NROW];
    int l, i;
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NR; ++i) qref[i][l] = c->qref[m * NR + i];
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
    }
    { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; three_arm_FFF_crecord_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l)
      for (i = 0; i < NROW; ++i) rows[(m0 + l) * NROW + i] = row[i][l];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of the mic law for every running member of a three_arm_FFF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (three_arm_FFF_fmeas), the law (three_arm_mic) and the path (three_arm_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 6),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void three_arm_FFF_mic_sample_v(three_arm_FFF_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 18, NQ = 9, NT = 6, NP = 55, NWP = 8, NL = 3,
         NF = 6, NEE = 6, NCP = 15, NPP = 7 };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv tv, y[NY], q[NQ], qd[NQ], tau[NT], P[NP], WP[NWP], WX[3], TI[NL], CP[NCP], PP[NPP];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv tau_cmd[NT], t_cmd[NL], td[NL], t_meas[NL], te[NL], F_cmd[NF], pd[3], ee[NEE], px[3], pv[3], pa[3];
    int l, i, any = 0;
    for (i = 0; i < NCP; ++i) CP[i] = cd_splat(cp[i]);
    for (i = 0; i < NPP; ++i) PP[i] = cd_splat(pp[i]);
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      any |= m0 + l < c->n_mem && !c->status[m];
      tv[l] = c->t[m];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NQ; ++i) { q[i][l] = c->q[m * NQ + i]; qd[i][l] = c->qd[m * NQ + i]; }
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
      for (i = 0; i < NL; ++i) TI[i][l] = t_int[m * NL + i];
    }
    if (!any) continue;
    { const cdv* a[3] = {q + NQ - 3, qd + NQ - 3, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
      three_arm_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      three_arm_FFF_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, TI, P, CP, PP};
      cdv* o[8] = {tau_cmd, t_cmd, td, t_meas, te, F_cmd, pd, ee};
      three_arm_mic_v(a, o); }
    { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {px, pv, pa}; three_arm_path_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = m0 + l;
      if (c->status[m]) continue;
      for (i = 0; i < NT; ++i) law_tau[m * NT + i] = tau_cmd[i][l];
      for (i = 0; i < NL; ++i) { t_des[m * NL + i] = td[i][l]; t_err[m * NL + i] = te[i][l]; }
      for (i = 0; i < NEE; ++i) ee_des[m * NEE + i] = ee[i][l];
      for (i = 0; i < 3; ++i) { pose_des[m * 3 + i] = px[i][l]; vel_des[m * 3 + i] = pv[i][l]; }
    }
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of the aoc law for every running member of a three_arm_FFF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (three_arm_FFF_fmeas), the law (three_arm_aoc) and the path (three_arm_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 6),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void three_arm_FFF_aoc_sample_v(three_arm_FFF_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 18, NQ = 9, NT = 6, NP = 55, NWP = 8, NL = 3,
         NF = 6, NEE = 6, NCP = 15, NPP = 7 };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv tv, y[NY], q[NQ], qd[NQ], tau[NT], P[NP], WP[NWP], WX[3], TI[NL], CP[NCP], PP[NPP];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv tau_cmd[NT], t_cmd[NL], td[NL], t_meas[NL], te[NL], F_cmd[NF], pd[3], ee[NEE], px[3], pv[3], pa[3];
    int l, i, any = 0;
    for (i = 0; i < NCP; ++i) CP[i] = cd_splat(cp[i]);
    for (i = 0; i < NPP; ++i) PP[i] = cd_splat(pp[i]);
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      any |= m0 + l < c->n_mem && !c->status[m];
      tv[l] = c->t[m];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NQ; ++i) { q[i][l] = c->q[m * NQ + i]; qd[i][l] = c->qd[m * NQ + i]; }
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
      for (i = 0; i < NL; ++i) TI[i][l] = t_int[m * NL + i];
    }
    if (!any) continue;
    { const cdv* a[3] = {q + NQ - 3, qd + NQ - 3, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
      three_arm_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      three_arm_FFF_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, TI, P, CP, PP};
      cdv* o[8] = {tau_cmd, t_cmd, td, t_meas, te, F_cmd, pd, ee};
      three_arm_aoc_v(a, o); }
    { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {px, pv, pa}; three_arm_path_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = m0 + l;
      if (c->status[m]) continue;
      for (i = 0; i < NT; ++i) law_tau[m * NT + i] = tau_cmd[i][l];
      for (i = 0; i < NL; ++i) { t_des[m * NL + i] = td[i][l]; t_err[m * NL + i] = te[i][l]; }
      for (i = 0; i < NEE; ++i) ee_des[m * NEE + i] = ee[i][l];
      for (i = 0; i < 3; ++i) { pose_des[m * 3 + i] = px[i][l]; vel_des[m * 3 + i] = pv[i][l]; }
    }
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of the oic law for every running member of a three_arm_FFF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (three_arm_FFF_fmeas), the law (three_arm_oic) and the path (three_arm_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 6),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void three_arm_FFF_oic_sample_v(three_arm_FFF_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 18, NQ = 9, NT = 6, NP = 55, NWP = 8, NL = 3,
         NF = 6, NEE = 6, NCP = 15, NPP = 7 };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv tv, y[NY], q[NQ], qd[NQ], tau[NT], P[NP], WP[NWP], WX[3], TI[NL], CP[NCP], PP[NPP];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv tau_cmd[NT], t_cmd[NL], td[NL], t_meas[NL], te[NL], F_cmd[NF], pd[3], ee[NEE], px[3], pv[3], pa[3];
    int l, i, any = 0;
    for (i = 0; i < NCP; ++i) CP[i] = cd_splat(cp[i]);
    for (i = 0; i < NPP; ++i) PP[i] = cd_splat(pp[i]);
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      any |= m0 + l < c->n_mem && !c->status[m];
      tv[l] = c->t[m];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NQ; ++i) { q[i][l] = c->q[m * NQ + i]; qd[i][l] = c->qd[m * NQ + i]; }
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
      for (i = 0; i < NL; ++i) TI[i][l] = t_int[m * NL + i];
    }
    if (!any) continue;
    { const cdv* a[3] = {q + NQ - 3, qd + NQ - 3, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
      three_arm_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      three_arm_FFF_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, TI, P, CP, PP};
      cdv* o[8] = {tau_cmd, t_cmd, td, t_meas, te, F_cmd, pd, ee};
      three_arm_oic_v(a, o); }
    { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {px, pv, pa}; three_arm_path_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = m0 + l;
      if (c->status[m]) continue;
      for (i = 0; i < NT; ++i) law_tau[m * NT + i] = tau_cmd[i][l];
      for (i = 0; i < NL; ++i) { t_des[m * NL + i] = td[i][l]; t_err[m * NL + i] = te[i][l]; }
      for (i = 0; i < NEE; ++i) ee_des[m * NEE + i] = ee[i][l];
      for (i = 0; i < 3; ++i) { pose_des[m * 3 + i] = px[i][l]; vel_des[m * 3 + i] = pv[i][l]; }
    }
  }
}

CASADI_SYMBOL_EXPORT int three_arm_FFF_batch_lanes(void) { return CD_LANES; }
