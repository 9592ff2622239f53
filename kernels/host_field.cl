// The host galaxy's field at particle positions (galactocentric, double precision):
// the smooth part from a bicubic Hermite table in (u = ln r, theta), the disks from
// their closed-form ansatz potentials 4 pi G Sigma(r) H(z) (see potential/device_table.h).
// Writes ext[i] = (a_x, a_y, a_z, Phi) for all particles or an index list.
//
// Each work item handles HF_VW particles in explicit double vectors: PoCL leaves
// scalar code of this kind unvectorised, so CPUs get HF_VW = 8; GPUs use HF_VW = 1.
// Per-particle choices are vector selects (?:), never branches.

#ifndef HF_VW
#define HF_VW 1
#endif

#define HF_CAT_(a, b) a##b
#define HF_CAT(a, b) HF_CAT_(a, b)
#if HF_VW == 1
#define realv double
#define intv int
#define convert_intv convert_int
#define convert_realv convert_double
#define HF_VLOAD(p) ((p)[0])
#define HF_VSTORE(v, p) ((p)[0] = (v))
#else
#define realv HF_CAT(double, HF_VW)
#define intv HF_CAT(int, HF_VW)
#define convert_intv HF_CAT(convert_int, HF_VW)
#define convert_realv HF_CAT(convert_double, HF_VW)
#define HF_VLOAD(p) HF_CAT(vload, HF_VW)(0, p)
#define HF_VSTORE(v, p) HF_CAT(vstore, HF_VW)(v, 0, p)
#endif

// One disk (sigma0, r_d, z_d, r_hole, eps in s0..s4): adds its potential and -dPhi/dR, -dPhi/dz.
// The vertical-profile choice is per disk, the same for every particle.
inline void gc_disk(const double8 d, const double four_pi_G, const realv R, const realv z, const realv r,
                    realv* phi, realv* aR, realv* az) {
  const double sigma0 = d.s0, rd = d.s1, zd = d.s2, rh = d.s3, eps = d.s4;
  const realv rs = fmax(r, 1e-300);  // r = 0 only matters for a disk without a hole
  realv f = -r / rd, df = (realv)(-1.0 / rd);
  if (rh > 0.0) {
    f -= rh / rs;
    df += rh / (rs * rs);
  }
  if (eps != 0.0) {
    f += eps * cos(r / rd);
    df -= eps * sin(r / rd) / rd;
  }
  const realv s = sigma0 * exp(fmax(f, -700.0));
  const realv ds = s * df;
  // H(z) and H'(z)
  const realv azz = fabs(z), sgn = z < 0.0 ? (realv)(-1.0) : (realv)(1.0);
  realv H, dH;
  if (zd > 0.0) {
    const realv a = azz / zd, em1 = expm1(-a);
    H = 0.5 * zd * (em1 + a);
    dH = -0.5 * sgn * em1;
  } else if (zd < 0.0) {
    const double dd = -zd;
    const realv y = azz / (2.0 * dd);
    H = dd * (y + log1p(exp(-2.0 * y)) - M_LN2);
    dH = 0.5 * sgn * tanh(y);
  } else {
    H = 0.5 * azz;
    dH = 0.5 * sgn;
  }
  *phi += four_pi_G * s * H;
  *aR -= four_pi_G * ds * (R / rs) * H;
  *az -= four_pi_G * (ds * (z / rs) * H + s * dH);
}

// Cubic Hermite basis on [0, 1]: value weights h0, h1, slope weights g0, g1, and their derivatives.
#define HF_HERMITE(t, h0, g0, h1, g1, dh0, dg0, dh1, dg1) \
  const realv h0 = (2.0 * t - 3.0) * t * t + 1.0;        \
  const realv g0 = ((t - 2.0) * t + 1.0) * t;            \
  const realv h1 = (3.0 - 2.0 * t) * t * t;              \
  const realv g1 = (t - 1.0) * t * t;                    \
  const realv dh0 = 6.0 * t * (t - 1.0);                 \
  const realv dg0 = (3.0 * t - 4.0) * t + 1.0;           \
  const realv dh1 = -dh0;                                \
  const realv dg1 = (3.0 * t - 2.0) * t;

__kernel void host_field(const uint n, __global const uint* index, const int use_index, __global const double4* pos,
                         __global const double4* table, const uint n_u, const uint n_theta, const double u0,
                         const double du, const double dtheta, const double r_far, const double phi_far,
                         __global const double8* disks, const uint n_disks, const double four_pi_G,
                         __global double4* ext) {
  const uint first = get_global_id(0) * HF_VW;
  if (first >= n) return;
  const uint count = min((uint)HF_VW, n - first);

  double px[HF_VW], py[HF_VW], pz[HF_VW];
  uint ids[HF_VW];
  for (uint l = 0; l < HF_VW; ++l) {
    const uint i = gc_target(index, use_index, first + min(l, count - 1));
    const double4 p = pos[i];
    ids[l] = i;
    px[l] = p.x;
    py[l] = p.y;
    pz[l] = p.z;
  }
  const realv x = HF_VLOAD(px), y = HF_VLOAD(py), z = HF_VLOAD(pz);
  const realv R = sqrt(x * x + y * y);
  const realv r = sqrt(R * R + z * z);
  const realv az_abs = fabs(z);

  // Smooth part: the cell in (u, theta), its 4 corner nodes (gathered per lane).
  const double r_min = exp(u0);
  const realv rc = clamp(r, r_min, r_far);
  const realv fu = (log(rc) - u0) / du;
  const realv ft = atan2(R, az_abs) / dtheta;
  const intv ku = min(convert_intv(fu), (intv)(n_u - 2));
  const intv kt = min(convert_intv(ft), (intv)(n_theta - 2));
  const realv t = fu - convert_realv(ku), s = ft - convert_realv(kt);
  int cell[HF_VW];
  HF_VSTORE(ku * (int)n_theta + kt, cell);
  double c[16][HF_VW];  // corners 00, 01, 10, 11 x (f, f_u, f_theta, f_u_theta)
  for (uint l = 0; l < HF_VW; ++l) {
    const double4 n00 = table[cell[l]], n01 = table[cell[l] + 1];
    const double4 n10 = table[cell[l] + n_theta], n11 = table[cell[l] + n_theta + 1];
    c[0][l] = n00.x; c[1][l] = n00.y; c[2][l] = n00.z; c[3][l] = n00.w;
    c[4][l] = n01.x; c[5][l] = n01.y; c[6][l] = n01.z; c[7][l] = n01.w;
    c[8][l] = n10.x; c[9][l] = n10.y; c[10][l] = n10.z; c[11][l] = n10.w;
    c[12][l] = n11.x; c[13][l] = n11.y; c[14][l] = n11.z; c[15][l] = n11.w;
  }
  HF_HERMITE(t, a0, b0, a1, b1, da0, db0, da1, db1)
  HF_HERMITE(s, e0, q0, e1, q1, de0, dq0, de1, dq1)
  // Corner k (u side A/B, theta side E/Q): value, u-slope, theta-slope and cross terms.
#define HF_CORNER(k, A, B, E, Q) \
  ((A) * (E) * HF_VLOAD(c[k]) + du * (B) * (E) * HF_VLOAD(c[k + 1]) + dtheta * (A) * (Q) * HF_VLOAD(c[k + 2]) + \
   du * dtheta * (B) * (Q) * HF_VLOAD(c[k + 3]))
  realv phi = HF_CORNER(0, a0, b0, e0, q0) + HF_CORNER(4, a0, b0, e1, q1) + HF_CORNER(8, a1, b1, e0, q0) +
              HF_CORNER(12, a1, b1, e1, q1);
  const realv f_t = HF_CORNER(0, da0, db0, e0, q0) + HF_CORNER(4, da0, db0, e1, q1) + HF_CORNER(8, da1, db1, e0, q0) +
                    HF_CORNER(12, da1, db1, e1, q1);
  const realv f_s = HF_CORNER(0, a0, b0, de0, dq0) + HF_CORNER(4, a0, b0, de1, dq1) + HF_CORNER(8, a1, b1, de0, dq0) +
                    HF_CORNER(12, a1, b1, de1, dq1);
#undef HF_CORNER
  realv dphi_dr = f_t / (du * rc);
  realv dphi_dth = f_s / dtheta;
  // Beyond the table: the field of a point mass with the same potential.
  const realv far_phi = phi_far * r_far / fmax(r, r_far);
  phi = r >= r_far ? far_phi : phi;
  dphi_dr = r >= r_far ? -far_phi / fmax(r, r_far) : dphi_dr;
  dphi_dth = r >= r_far ? (realv)(0.0) : dphi_dth;

  const realv rs = fmax(r, 1e-300);
  const realv sin_t = R / rs, cos_t = az_abs / rs;
  realv aR = -(dphi_dr * sin_t + dphi_dth * cos_t / rs);
  realv az = -(dphi_dr * cos_t - dphi_dth * sin_t / rs) * (z < 0.0 ? (realv)(-1.0) : (realv)(1.0));
  for (uint d = 0; d < n_disks; ++d) gc_disk(disks[d], four_pi_G, R, z, r, &phi, &aR, &az);
  const realv cx = R > 0.0 ? x / R : (realv)(0.0), cy = R > 0.0 ? y / R : (realv)(0.0);

  double ox[HF_VW], oy[HF_VW], oz[HF_VW], op[HF_VW];
  HF_VSTORE(aR * cx, ox);
  HF_VSTORE(aR * cy, oy);
  HF_VSTORE(az, oz);
  HF_VSTORE(phi, op);
  for (uint l = 0; l < count; ++l) ext[ids[l]] = (double4)(ox[l], oy[l], oz[l], op[l]);
}
