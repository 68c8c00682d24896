//! The brush tyre: tread elements (bristles) on a flexible carcass, a parabolic or trapezoidal
//! contact pressure, friction that falls with sliding speed and with contact pressure, and a
//! vertical spring linear in the inflation pressure that stiffens with speed.
//!
//! ## Equations (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), sections 3.2 and 3.3;
//! the string model of section 5.3 for the relaxation length)
//! * Vertical: deflection rho = Fz / k_z with k_z = (k_z0 + k_zp p)(1 + c_v |V|): linear in
//!   pressure and independent of load, as seed 002's finite-element and measured tyre shows; the
//!   speed term is the centrifugal stiffening of the belt (MF's q_V2 plays the same role), which
//!   shortens the contact at speed and so lowers Fy at small slip and Mz (seed 002).
//! * Contact: half-length a = q_a sqrt(2 R rho - rho^2) (the chord of the deflected circle),
//!   width 2b = w (1 - exp(-rho / rho_w)) (the shoulders come into contact as the tyre deflects),
//!   area = pi a b (elliptic footprint).
//! * Pressure along the contact, q_z(x) per unit length with integral Fz: parabolic
//!   q_z = (3 Fz / 4 a)(1 - (x/a)^2), or trapezoidal (flat in the middle, falling linearly to
//!   zero over the fraction e of the half-length at each end, q_z = Fz / (a (2 - e)) on the flat),
//!   shaped by load and pressure through the deflection: e = e_nom sqrt(rho_nom / rho) (a deeper
//!   deflection flattens it; [`BrushTire::ramp_fraction`]).
//! * Slip: theoretical slips sigma_x = kappa / (1 + kappa), sigma_y = tan(alpha_e) / (1 + kappa)
//!   plus c_gamma gamma (camber as an extra side slip, a linear camber thrust that saturates with
//!   the rest); alpha_e = alpha - Mz / c_psi, the slip left after the carcass twists under the
//!   aligning moment (torsional stiffness c_psi; solved by Newton's method).
//! * Tread elements (`elements` of them, equally spaced from the leading edge x = a to the
//!   trailing edge x = -a): each element's tip moves relative to its base by sigma dx per step
//!   while it adheres (Pacejka 3.12), so its stress is q = (c_px u_x, c_py u_y); where |q| would
//!   exceed the local friction limit mu q_z(x) the element slides at that limit (direction of q).
//!   Marching from the leading edge also lets an element adhere again where the limit rises (the
//!   trapezoid's ramp). Fx = sum q_x dx, Fy = -sum q_y dx, Mz = -sum x q_y dx (ISO-W).
//! * Carcass lateral stiffness c_cy: the contact line shifts sideways by v = Fy / c_cy, so the
//!   load acts off the wheel plane, Mx = Fz v, and the longitudinal force has an arm,
//!   Mz -= v Fx (the brush analogue of MF's s Fx term).
//! * The carcass's stiffnesses follow the inflation pressure p: c_cy = c_cy0 + c_cyp p and
//!   c_psi = c_psi0 + c_psip p, a structural part and the inflated membrane's (the string
//!   model's tension and foundation stiffness both grow with p: Pacejka 2012 section 5.3).
//!   With a string relaxation length sigma_c the carcass also bends under the lateral force
//!   and turns the contact line by v / sigma_c (the string's slope at the leading edge): the
//!   slip the tread sees is alpha_e = alpha - Mz / c_psi + Fy / (c_cy sigma_c), and the
//!   cornering stiffness at zero slip C = C_t / (1 + C_t a / (3 c_psi) + C_t / (c_cy sigma_c))
//!   with C_t = 2 c_py a^2. The tread's share falls with pressure (shorter contact), the
//!   carcass's rises: at nominal and high loads, where the carcass dominates, the cornering
//!   stiffness rises with pressure (the truck-tyre study's Fig. 14); at light loads it
//!   levels off, as measured tyres do.
//! * Friction: mu = mu_0 / (1 + k_v V_s) x (p_c / p_ref)^(-n_p) x (Fz / Fz_0)^(-n_z), V_s =
//!   |V| |sigma| the sliding speed, p_c = Fz / area the mean contact pressure and Fz_0 the
//!   nominal load: rubber friction falls with sliding speed and with the load it carries.
//! * Relaxation lengths (string model): sigma_alpha = C_Falpha / c_cy, sigma_kappa = C_Fkappa /
//!   c_cx with the cornering and slip stiffnesses 2 c_p a^2 (zero for a rigid carcass); the
//!   lateral transient is first order in travelled distance ([`lateral_transient`]).
//!
//! With a rigid carcass (no c_cy, c_psi), no speed stiffening and the parabolic pressure, the
//! elements reproduce Pacejka's closed forms (3.35, 3.38: Fiala's brush): the tests check that.
//!
//! Deviations and limits: with a Coulomb road the saturated lateral force hardly depends on
//! the pressure (the truck-tyre study's finite-element tyre gives more at higher pressure at
//! 6-12 deg); anisotropic tread stiffness (c_px != c_py) in combined slip uses the
//! stress direction for sliding (the usual generalisation, not an exact solution); no rolling
//! resistance moment (My NaN); the carcass shift is uniform along the contact (no string
//! bending in steady state).

use kingpin_tire::{ModelError, OperatingPoint, TireModel, TireOutput};
use serde::{Deserialize, Serialize};

/// The contact pressure distribution along the contact length.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PressureShape {
    /// (3 Fz / 4 a)(1 - (x/a)^2).
    #[default]
    Parabolic,
    /// Flat in the middle, linear ramps over `trapezoid_ramp_fraction` of the half-length.
    Trapezoidal,
}

/// The rigid-ring parameters of the modal test ([`crate::rig::modal`]): the belt as a rigid
/// ring on the sidewall springs, the hub held, the contact as a residual spring to the drum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RingParams {
    /// Mass of the belt and tread (the ring) \[kg\].
    pub belt_mass_kg: f64,
    /// Residual (contact) vertical stiffness between belt and road [N/m]; the sidewall's
    /// radial stiffness follows from it and the tyre's vertical stiffness (springs in series).
    pub contact_vertical_stiffness_n_per_m: f64,
    /// Sidewall longitudinal (fore-aft) stiffness at zero pressure [N/m].
    pub sidewall_longitudinal_structure_n_per_m: f64,
    /// Sidewall longitudinal stiffness per pascal [N/m/Pa].
    pub sidewall_longitudinal_per_pa: f64,
    /// Residual longitudinal stiffness of the contact [N/m].
    pub contact_longitudinal_stiffness_n_per_m: f64,
    /// Damping ratio of each mode [-].
    #[serde(default = "zeta")]
    pub damping_ratio: f64,
}

fn zeta() -> f64 {
    0.05
}

/// The parameters of a brush tyre, SI units (the TOML file's keys).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BrushParams {
    /// Name.
    pub name: String,
    /// Unloaded radius R \[m\].
    pub unloaded_radius_m: f64,
    /// Nominal load \[N\].
    pub nominal_load_n: f64,
    /// Nominal inflation pressure \[Pa\].
    pub nominal_pressure_pa: f64,
    /// Vertical stiffness at zero gauge pressure (the structure's share) [N/m].
    pub vertical_stiffness_structure_n_per_m: f64,
    /// Vertical stiffness per pascal of inflation pressure [N/m/Pa].
    pub vertical_stiffness_per_pa: f64,
    /// Relative stiffening of the vertical spring per m/s of speed, c_v [s/m] (0: none).
    #[serde(default)]
    pub vertical_stiffness_per_speed_s_per_m: f64,
    /// Contact-length factor q_a [-] (1: the chord of the deflected circle).
    #[serde(default = "chord_length_factor")]
    pub contact_length_factor: f64,
    /// Tread width w \[m\].
    pub tread_width_m: f64,
    /// Deflection over which the full width comes into contact, rho_w \[m\].
    pub width_deflection_m: f64,
    /// Contact pressure distribution.
    #[serde(default)]
    pub pressure_distribution: PressureShape,
    /// Trapezoidal pressure: the ramp at each end as a fraction of the half-length, e [-].
    #[serde(default = "ramp")]
    pub trapezoid_ramp_fraction: f64,
    /// Tread elements along the contact length.
    #[serde(default = "elements")]
    pub elements: usize,
    /// Tread lateral stiffness per unit length of contact, c_py [N/m^2].
    pub tread_lateral_stiffness_n_per_m2: f64,
    /// Tread longitudinal stiffness per unit length, c_px [N/m^2].
    pub tread_longitudinal_stiffness_n_per_m2: f64,
    /// Carcass lateral stiffness c_cy [N/m], its structural part (absent with no per-pascal
    /// part: rigid).
    #[serde(default)]
    pub carcass_lateral_stiffness_n_per_m: Option<f64>,
    /// The inflation pressure's share of the carcass lateral stiffness [N/m/Pa]: c_cy = c_cy0
    /// + this x p (the membrane tension of the inflated carcass, as string models have it).
    #[serde(default)]
    pub carcass_lateral_stiffness_per_pa: f64,
    /// The carcass string's relaxation length sigma_c \[m\]: with it the carcass bends under
    /// the lateral force and turns the contact line by v / sigma_c, softening the cornering
    /// stiffness as C / (1 + C / (c_cy sigma_c)) (absent: the contact line only shifts).
    #[serde(default)]
    pub carcass_relaxation_length_m: Option<f64>,
    /// Carcass longitudinal stiffness c_cx [N/m] (absent: rigid), for the relaxation length.
    #[serde(default)]
    pub carcass_longitudinal_stiffness_n_per_m: Option<f64>,
    /// Carcass torsional stiffness c_psi [N m/rad], its structural part (absent with no
    /// per-pascal part: rigid).
    #[serde(default)]
    pub carcass_torsional_stiffness_nm_per_rad: Option<f64>,
    /// The inflation pressure's share of the torsional stiffness [N m/rad/Pa].
    #[serde(default)]
    pub carcass_torsional_stiffness_per_pa: f64,
    /// Static friction coefficient mu_0 [-].
    pub friction: f64,
    /// Fall of friction with sliding speed k_v [s/m].
    #[serde(default)]
    pub friction_speed_decay_s_per_m: f64,
    /// Fall of friction with contact pressure: exponent n_p [-] (0: none).
    #[serde(default)]
    pub friction_pressure_exponent: f64,
    /// Reference contact pressure p_ref \[Pa\].
    #[serde(default = "pref")]
    pub friction_reference_pressure_pa: f64,
    /// Fall of friction with load: exponent n_z [-] of (Fz / nominal load)^-n_z (0: none). The
    /// tread's own load sensitivity, apart from the mean contact pressure (which the inflation
    /// pressure moves too).
    #[serde(default)]
    pub friction_load_exponent: f64,
    /// Camber side slip per radian of inclination, c_gamma [-] (ISO-W sign).
    #[serde(default)]
    pub camber_slip_per_rad: f64,
    /// The rigid ring of the modal test (optional).
    #[serde(default)]
    pub ring: Option<RingParams>,
}

fn chord_length_factor() -> f64 {
    1.0
}
fn pref() -> f64 {
    5e5
}
fn ramp() -> f64 {
    0.3
}
fn elements() -> usize {
    100
}

/// What the brush model computes beyond the common tyre outputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BrushState {
    /// Vertical deflection \[m\].
    pub deflection: f64,
    /// Vertical stiffness [N/m].
    pub vertical_stiffness: f64,
    /// Contact half-length a \[m\].
    pub half_length: f64,
    /// Contact width 2b \[m\].
    pub width: f64,
    /// Contact area [m^2].
    pub area: f64,
    /// Mean contact pressure \[Pa\].
    pub contact_pressure: f64,
    /// Friction coefficient used [-].
    pub friction: f64,
    /// Fraction of the contact length in adhesion [-].
    pub adhesion_fraction: f64,
    /// The slip angle left after the carcass twist, alpha_e \[rad\].
    pub effective_alpha: f64,
    /// Lateral shift of the contact line, v = Fy / c_cy \[m\].
    pub lateral_shift: f64,
    /// Forces and moments [N, N m].
    pub fx: f64,
    /// Lateral force.
    pub fy: f64,
    /// Overturning moment Fz v.
    pub mx: f64,
    /// Aligning moment.
    pub mz: f64,
    /// Pneumatic trail -Mz / Fy \[m\] (a/3 at zero slip, parabolic pressure, rigid carcass).
    pub trail: f64,
}

/// A brush tyre.
#[derive(Debug, Clone, PartialEq)]
pub struct BrushTire {
    /// Its parameters.
    pub p: BrushParams,
}

/// A parameter file that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum BrushError {
    /// TOML or a key.
    #[error("{file}: {message}")]
    File {
        /// The file.
        file: String,
        /// What.
        message: String,
    },
}

/// The contact forces of the tread elements at one effective slip.
struct Contact {
    fx: f64,
    fy: f64,
    mz: f64,
    adhesion: f64,
    /// d(Mz)/d(sigma_y), friction law included (for the carcass-twist Newton step).
    dmz_dsy: f64,
    /// d(Fx)/d(sigma_y) and d(Fy)/d(sigma_y), for the final linear correction.
    dfx_dsy: f64,
    dfy_dsy: f64,
}

impl BrushTire {
    /// From a TOML parameter file's text; `file` names it in messages.
    pub fn from_toml(text: &str, file: &str) -> Result<BrushTire, BrushError> {
        let p: BrushParams = toml::from_str(text).map_err(|e| BrushError::File {
            file: file.into(),
            message: e.to_string(),
        })?;
        let bad = |message: String| BrushError::File {
            file: file.into(),
            message,
        };
        let checks = [
            ("unloaded_radius_m", p.unloaded_radius_m),
            ("nominal_load_n", p.nominal_load_n),
            ("nominal_pressure_pa", p.nominal_pressure_pa),
            ("tread_width_m", p.tread_width_m),
            ("width_deflection_m", p.width_deflection_m),
            ("tread_lateral_stiffness_n_per_m2", p.tread_lateral_stiffness_n_per_m2),
            ("tread_longitudinal_stiffness_n_per_m2", p.tread_longitudinal_stiffness_n_per_m2),
            ("friction", p.friction),
            ("contact_length_factor", p.contact_length_factor),
            ("friction_reference_pressure_pa", p.friction_reference_pressure_pa),
            ("trapezoid_ramp_fraction", p.trapezoid_ramp_fraction),
        ];
        for (k, v) in checks {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(format!("{k} = {v} must be positive")));
            }
        }
        for (k, v) in [
            ("carcass_lateral_stiffness_n_per_m", p.carcass_lateral_stiffness_n_per_m),
            ("carcass_longitudinal_stiffness_n_per_m", p.carcass_longitudinal_stiffness_n_per_m),
            ("carcass_torsional_stiffness_nm_per_rad", p.carcass_torsional_stiffness_nm_per_rad),
        ] {
            if let Some(v) = v {
                if !(v.is_finite() && v > 0.0) {
                    return Err(bad(format!("{k} = {v} must be positive (leave it out for a rigid carcass)")));
                }
            }
        }
        for (k, v) in [
            ("carcass_lateral_stiffness_per_pa", p.carcass_lateral_stiffness_per_pa),
            ("carcass_torsional_stiffness_per_pa", p.carcass_torsional_stiffness_per_pa),
            ("friction_load_exponent", p.friction_load_exponent),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(format!("{k} = {v} must be 0 or more")));
            }
        }
        if let Some(s) = p.carcass_relaxation_length_m {
            if !(s.is_finite() && s > 0.0 && s < 5.0 * p.unloaded_radius_m) {
                return Err(bad(format!(
                    "carcass_relaxation_length_m = {s} m must be positive and below 5 unloaded radii"
                )));
            }
            if p.carcass_lateral_stiffness_n_per_m.is_none() && p.carcass_lateral_stiffness_per_pa == 0.0 {
                return Err(bad(
                    "carcass_relaxation_length_m needs a carcass lateral stiffness (carcass_lateral_stiffness_n_per_m or _per_pa)".into(),
                ));
            }
        }
        // magnitudes no tyre has: most often another unit than the key names
        let ranges = [
            ("unloaded_radius_m", p.unloaded_radius_m, 0.1, 2.0, "m", "mm given as m?"),
            ("tread_width_m", p.tread_width_m, 0.02, 1.5, "m", "mm given as m?"),
            (
                "width_deflection_m",
                p.width_deflection_m,
                0.0,
                0.5 * p.unloaded_radius_m,
                "m",
                "mm given as m?",
            ),
            ("nominal_load_n", p.nominal_load_n, 10.0, 5e5, "N", "kN given as N, or N as kN?"),
            (
                "nominal_pressure_pa",
                p.nominal_pressure_pa,
                2e4,
                2e7,
                "Pa",
                "kPa or bar given as Pa?",
            ),
            (
                "friction_reference_pressure_pa",
                p.friction_reference_pressure_pa,
                2e4,
                2e7,
                "Pa",
                "kPa or bar given as Pa?",
            ),
            ("friction", p.friction, 0.0, 5.0, "", "more than any rubber on any road"),
        ];
        for (k, v, lo, hi, unit, cause) in ranges {
            if !(lo..=hi).contains(&v) {
                return Err(bad(format!(
                    "{k} = {v} {unit} is outside what a tyre has ({lo} to {hi} {unit}): {cause}"
                )));
            }
        }
        if p.trapezoid_ramp_fraction > 1.0 {
            return Err(bad(format!(
                "trapezoid_ramp_fraction = {} must be at most 1",
                p.trapezoid_ramp_fraction
            )));
        }
        if !(4..=10_000).contains(&p.elements) {
            return Err(bad(format!("elements = {} must be between 4 and 10000", p.elements)));
        }
        if !(p.vertical_stiffness_per_speed_s_per_m.is_finite() && p.vertical_stiffness_per_speed_s_per_m >= 0.0) {
            return Err(bad("vertical_stiffness_per_speed_s_per_m must be >= 0".into()));
        }
        if !(p.vertical_stiffness_structure_n_per_m >= 0.0 && p.vertical_stiffness_per_pa >= 0.0)
            || p.vertical_stiffness_structure_n_per_m + p.vertical_stiffness_per_pa * p.nominal_pressure_pa <= 0.0
        {
            return Err(bad("the vertical stiffness must be positive at the nominal pressure".into()));
        }
        if let Some(r) = &p.ring {
            let ok = [
                r.belt_mass_kg,
                r.contact_vertical_stiffness_n_per_m,
                r.contact_longitudinal_stiffness_n_per_m,
            ]
            .iter()
            .all(|v| v.is_finite() && *v > 0.0)
                && r.sidewall_longitudinal_structure_n_per_m >= 0.0
                && r.sidewall_longitudinal_per_pa >= 0.0
                && r.damping_ratio >= 0.0
                && r.damping_ratio < 1.0;
            if !ok {
                return Err(bad("[ring]: masses and stiffnesses must be positive, 0 <= damping_ratio < 1".into()));
            }
        }
        Ok(BrushTire { p })
    }

    /// The carcass's lateral and torsional stiffnesses at pressure `p` \[Pa\]: the structural
    /// part plus the pressure's, None for a rigid carcass.
    pub fn carcass(&self, p: f64) -> (Option<f64>, Option<f64>) {
        let q = &self.p;
        let of = |base: Option<f64>, per_pa: f64| match (base, per_pa > 0.0) {
            (None, false) => None,
            (b, _) => Some(b.unwrap_or(0.0) + per_pa * p.max(0.0)),
        };
        (
            of(q.carcass_lateral_stiffness_n_per_m, q.carcass_lateral_stiffness_per_pa),
            of(q.carcass_torsional_stiffness_nm_per_rad, q.carcass_torsional_stiffness_per_pa),
        )
    }

    /// Vertical stiffness at pressure `p`, standing still [N/m] (the quasi-static rig's).
    pub fn vertical_stiffness(&self, p: f64) -> f64 {
        self.p.vertical_stiffness_structure_n_per_m + self.p.vertical_stiffness_per_pa * p
    }

    /// The trapezoid's ramp fraction at deflection `rho`: the file's value at the nominal load
    /// and pressure, scaled by sqrt(rho_nom / rho) (a deeper deflection flattens the pressure
    /// along the contact: more load, or less pressure), within [0.05, 1].
    pub fn ramp_fraction(&self, rho: f64) -> f64 {
        let q = &self.p;
        let rho_nom = q.nominal_load_n / self.vertical_stiffness(q.nominal_pressure_pa);
        if rho <= 0.0 {
            return 1.0;
        }
        (q.trapezoid_ramp_fraction * (rho_nom / rho).sqrt()).clamp(0.05, 1.0)
    }

    /// The tread elements' forces at the theoretical slips (sx, sy), friction `mu`, ramp
    /// fraction `e`; `dmu` is d(ln mu)/d(sigma_y), for the derivative of the friction limit.
    #[allow(clippy::too_many_arguments)]
    fn contact(&self, n: usize, fz: f64, a: f64, e: f64, mu: f64, dmu: f64, sx: f64, sy: f64) -> Contact {
        let q = &self.p;
        let dx = 2.0 * a / n as f64;
        let (cx, cy) = (q.tread_longitudinal_stiffness_n_per_m2, q.tread_lateral_stiffness_n_per_m2);
        // the friction limit per unit length, mu q_z(x), as a function of xi = x / a: the
        // element's mean line load (the parabola integrated exactly over the element)
        let dxi = 2.0 / n as f64;
        let (par, par_c) = (0.75 * mu * fz / a, 1.0 - dxi * dxi / 12.0);
        let (flat, inv_e) = (mu * fz / (a * (2.0 - e)), 1.0 / e);
        let parabolic = q.pressure_distribution == PressureShape::Parabolic;
        // the tip moves sigma dx relative to the base per step (half a step to the first)
        let (stx, sty) = (cx * sx * dx, cy * sy * dx);
        let (mut tx, mut ty) = (0.5 * stx, 0.5 * sty);
        // and the stress's derivatives with respect to sigma_y
        let dstep = cy * dx;
        let (mut dtx, mut dty) = (0.0, 0.5 * dstep);
        let (mut sum_x, mut sum_y, mut sum_m, mut stuck) = (0.0, 0.0, 0.0, 0usize);
        let (mut sum_dx, mut sum_dy, mut sum_dm) = (0.0, 0.0, 0.0);
        let mut xi = 1.0 + 0.5 * dxi;
        for i in 0..n {
            xi -= dxi;
            let limit = if parabolic {
                par * (par_c - xi * xi)
            } else {
                flat * ((1.0 - xi.abs()) * inv_e).min(1.0)
            };
            if i > 0 {
                tx += stx;
                ty += sty;
                dty += dstep;
            }
            if sx == 0.0 {
                // pure side slip: the stress stays along y, no square root on the chain
                if ty.abs() > limit {
                    ty = limit.copysign(ty);
                    dty = ty * dmu;
                } else {
                    stuck += 1;
                }
                sum_y += ty;
                sum_m += xi * ty;
                sum_dy += dty;
                sum_dm += xi * dty;
                continue;
            }
            let t2 = tx * tx + ty * ty;
            if t2 > limit * limit {
                // sliding: the stress (and so the deflection) is what the limit allows; its
                // derivative loses the part along the stress and gains the limit's own
                let r = t2.sqrt();
                let k = limit / r;
                let along = (tx * dtx + ty * dty) / t2;
                tx *= k;
                ty *= k;
                dtx = k * (dtx - tx / k * along) + tx * dmu;
                dty = k * (dty - ty / k * along) + ty * dmu;
            } else {
                stuck += 1;
            }
            sum_x += tx;
            sum_y += ty;
            sum_m += xi * ty;
            sum_dx += dtx;
            sum_dy += dty;
            sum_dm += xi * dty;
        }
        // the moment of the stress, linear across an adhering element (slope -c_py sigma_y):
        // x t dx plus the exact correction t' dx^3 / 12 for each adhering element
        let correction = -cy * sy * dx * dx * dx / 12.0 * stuck as f64;
        Contact {
            fx: sum_x * dx,
            fy: -sum_y * dx,
            mz: -(sum_m * a * dx + correction),
            adhesion: stuck as f64 / n as f64,
            dmz_dsy: -(sum_dm * a * dx - cy * dx * dx * dx / 12.0 * stuck as f64),
            dfx_dsy: sum_dx * dx,
            dfy_dsy: -sum_dy * dx,
        }
    }

    /// The full state at an operating point (pressure 0: the nominal one).
    pub fn state(&self, op: &OperatingPoint) -> BrushState {
        let q = &self.p;
        let pr = if op.p > 0.0 { op.p } else { q.nominal_pressure_pa };
        let fz = op.fz.max(0.0);
        let kz = self.vertical_stiffness(pr) * (1.0 + q.vertical_stiffness_per_speed_s_per_m * op.vx.abs());
        let r = q.unloaded_radius_m;
        let rho = (fz / kz).min(r);
        let a = q.contact_length_factor * (2.0 * r * rho - rho * rho).max(0.0).sqrt();
        let width = q.tread_width_m * (1.0 - (-rho / q.width_deflection_m).exp());
        let area = std::f64::consts::PI * a * 0.5 * width;
        let pc = if area > 0.0 { fz / area } else { 0.0 };
        let ramp = self.ramp_fraction(rho);
        let pressure_factor = if q.friction_pressure_exponent != 0.0 && pc > 0.0 {
            (pc / q.friction_reference_pressure_pa).powf(-q.friction_pressure_exponent)
        } else {
            1.0
        } * if q.friction_load_exponent != 0.0 && fz > 0.0 {
            (fz / q.nominal_load_n).powf(-q.friction_load_exponent)
        } else {
            1.0
        };
        let one_k = 1.0 + op.kappa;
        let slips = |alpha: f64| -> (f64, f64) {
            if one_k.abs() > 1e-9 {
                (op.kappa / one_k, alpha.tan() / one_k + q.camber_slip_per_rad * op.gamma)
            } else {
                (op.kappa.signum() * 1e9, 0.0)
            }
        };
        let solve = |alpha: f64, n: usize| -> (Contact, f64) {
            let (sx, sy) = slips(alpha);
            let vs = op.vx.abs() * (sx * sx + sy * sy).sqrt();
            let mu = q.friction * pressure_factor / (1.0 + q.friction_speed_decay_s_per_m * vs);
            if fz <= 0.0 || a <= 0.0 {
                return (
                    Contact {
                        fx: 0.0,
                        fy: 0.0,
                        mz: 0.0,
                        adhesion: 1.0,
                        dmz_dsy: 0.0,
                        dfx_dsy: 0.0,
                        dfy_dsy: 0.0,
                    },
                    mu,
                );
            }
            // d(ln mu)/d(sigma_y) of the sliding-speed law
            let s_norm = (sx * sx + sy * sy).sqrt();
            let dmu = if s_norm > 0.0 {
                -q.friction_speed_decay_s_per_m * op.vx.abs() * sy / s_norm / (1.0 + q.friction_speed_decay_s_per_m * vs)
            } else {
                0.0
            };
            (self.contact(n, fz, a, ramp, mu, dmu, sx, sy), mu)
        };
        // the carcass twists under Mz: g(alpha_e) = alpha_e - alpha + Mz(alpha_e) / c_psi = 0.
        // Newton from the small-slip solution alpha / (1 + C (a/3) / c_psi) (exact in
        // adhesion) with the elements' own d(Mz)/d(sigma_y) (friction law included), first on a
        // quarter of the elements (to 1e-7 rad of that contact), then one pass on all of them
        // whose Newton step (of the order of the coarse contact's discretisation error, 1e-5
        // rad) is applied to the forces to first order: the remainder is of the order of
        // (step / alpha)^2, below 1e-7 of the forces. A step above 2e-5 rad goes on with full
        // passes.
        let n = q.elements;
        let (c_cy, c_psi) = self.carcass(pr);
        // the slip the carcass takes: its twist Mz / c_psi and, with a string relaxation length,
        // the contact line's turn v / sigma_c = Fy / (c_cy sigma_c) (Fy opposes the slip)
        let inv_psi = c_psi.map_or(0.0, |k| 1.0 / k);
        let inv_bend = match (c_cy, q.carcass_relaxation_length_m) {
            (Some(k), Some(sc)) => 1.0 / (k * sc),
            _ => 0.0,
        };
        let (mut alpha_e, c, mu) = if inv_psi == 0.0 && inv_bend == 0.0 {
            let (c, mu) = solve(op.alpha, n);
            (op.alpha, c, mu)
        } else {
            let c0 = 2.0 * q.tread_lateral_stiffness_n_per_m2 * a * a;
            let dsy = |x: f64| if one_k.abs() > 1e-9 { (1.0 + x.tan().powi(2)) / one_k } else { 0.0 };
            let g = |x: f64, c: &Contact| x - op.alpha + c.mz * inv_psi - c.fy * inv_bend;
            let dg = |x: f64, c: &Contact| 1.0 + (c.dmz_dsy * inv_psi - c.dfy_dsy * inv_bend) * dsy(x);
            let mut x = op.alpha / (1.0 + c0 * a / 3.0 * inv_psi + c0 * inv_bend);
            let coarse = (n / 4).max(16).min(n);
            for _ in 0..30 {
                let (c, _) = solve(x, coarse);
                let r = g(x, &c);
                x -= r / dg(x, &c);
                if r.abs() <= 1e-7 {
                    break;
                }
            }
            let (mut c, mut mu) = solve(x, n);
            for _ in 0..20 {
                let ds = dsy(x);
                let step = -g(x, &c) / dg(x, &c);
                if step.abs() <= 2e-5 {
                    c.fx += c.dfx_dsy * ds * step;
                    c.fy += c.dfy_dsy * ds * step;
                    c.mz += c.dmz_dsy * ds * step;
                    x += step;
                    break;
                }
                x += step;
                (c, mu) = solve(x, n);
            }
            (x, c, mu)
        };
        alpha_e = alpha_e.clamp(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
        let v = c_cy.map_or(0.0, |k| c.fy / k);
        let mz = c.mz - v * c.fx;
        let trail = if c.fy.abs() > 1e-9 * fz.max(1.0) { -mz / c.fy } else { a / 3.0 };
        BrushState {
            deflection: rho,
            vertical_stiffness: kz,
            half_length: a,
            width,
            area,
            contact_pressure: pc,
            friction: mu,
            adhesion_fraction: c.adhesion,
            effective_alpha: alpha_e,
            lateral_shift: v,
            fx: c.fx,
            fy: c.fy,
            mx: fz * v,
            mz,
            trail,
        }
    }

    /// Relaxation lengths (sigma_kappa, sigma_alpha) \[m\] at the state's contact half-length `a`
    /// and pressure `p`: the string model's C_F / c_c, 0 for a rigid carcass.
    pub fn relaxation_lengths(&self, a: f64, p: f64) -> (f64, f64) {
        let q = &self.p;
        let ck = 2.0 * q.tread_longitudinal_stiffness_n_per_m2 * a * a;
        let ca = self.cornering_stiffness(a, p);
        (
            q.carcass_longitudinal_stiffness_n_per_m.map_or(0.0, |c| ck / c),
            self.carcass(p).0.map_or(0.0, |c| ca / c),
        )
    }

    /// The cornering stiffness at zero slip [N/rad] for contact half-length `a` and pressure
    /// `p`: the tread's 2 c_py a^2, softened by the carcass twist (zero-slip trail a / 3) and,
    /// with a string relaxation length, by the carcass bending: C = C_t / (1 + C_t a / (3 c_psi)
    /// + C_t / (c_cy sigma_c)).
    pub fn cornering_stiffness(&self, a: f64, p: f64) -> f64 {
        let c_tread = 2.0 * self.p.tread_lateral_stiffness_n_per_m2 * a * a;
        let (c_cy, c_psi) = self.carcass(p);
        let twist = c_psi.map_or(0.0, |k| c_tread * a / (3.0 * k));
        let bend = match (c_cy, self.p.carcass_relaxation_length_m) {
            (Some(k), Some(sc)) => c_tread / (k * sc),
            _ => 0.0,
        };
        c_tread / (1.0 + twist + bend)
    }
}

/// The lateral force after a slip-angle step from 0 to `op.alpha` at distance 0, at the
/// travelled distances `s` \[m\]: the first-order (string model) response of the slip angle,
/// alpha'(s) = alpha (1 - exp(-s / sigma_alpha)), through the steady-state force
/// (Pacejka 2012 section 7.2, the non-lagging part left out). A rigid carcass responds at once.
pub fn lateral_transient(t: &BrushTire, op: &OperatingPoint, s: &[f64]) -> Vec<f64> {
    let a = t.state(op).half_length;
    let p = if op.p > 0.0 { op.p } else { t.p.nominal_pressure_pa };
    let (_, sigma) = t.relaxation_lengths(a, p);
    s.iter()
        .map(|d| {
            let f = if sigma > 0.0 { 1.0 - (-d / sigma).exp() } else { 1.0 };
            t.state(&OperatingPoint {
                alpha: op.alpha * f,
                ..*op
            })
            .fy
        })
        .collect()
}

impl TireModel for BrushTire {
    fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
        if !op.is_finite() {
            return Err(ModelError::Other("input is not finite".into()));
        }
        let s = self.state(op);
        let fz = op.fz.max(0.0);
        // cornering stiffness: 2 c_py a^2 of the tread, softened by the carcass (zero-slip
        // trail a / 3 whatever the pressure shape: no element slides there)
        let pr = if op.p > 0.0 { op.p } else { self.p.nominal_pressure_pa };
        let c_alpha = self.cornering_stiffness(s.half_length, pr);
        let (sigmax, sigmay) = self.relaxation_lengths(s.half_length, pr);
        Ok(TireOutput {
            fx: s.fx,
            fy: s.fy,
            fz,
            mx: s.mx,
            my: f64::NAN,
            mz: s.mz,
            kappa: op.kappa,
            alpha: op.alpha,
            gamma: op.gamma,
            phit: op.phit,
            vx: op.vx,
            p: if op.p > 0.0 { op.p } else { self.p.nominal_pressure_pa },
            re: self.p.unloaded_radius_m - s.deflection / 3.0,
            rho: s.deflection,
            contact_length: 2.0 * s.half_length,
            trail: s.trail,
            mux: s.friction,
            muy: s.friction,
            omega: op.vx / (self.p.unloaded_radius_m - s.deflection / 3.0),
            rl: self.p.unloaded_radius_m - s.deflection,
            contact_width: s.width,
            mzr: 0.0,
            cz: s.vertical_stiffness,
            kya: -c_alpha,
            kxk: 2.0 * self.p.tread_longitudinal_stiffness_n_per_m2 * s.half_length * s.half_length,
            sigmax,
            sigmay,
            ..TireOutput::default()
        })
    }
    fn nominal_load(&self) -> f64 {
        self.p.nominal_load_n
    }
    fn nominal_pressure(&self) -> Option<f64> {
        Some(self.p.nominal_pressure_pa)
    }
    fn unloaded_radius(&self) -> f64 {
        self.p.unloaded_radius_m
    }
    fn nominal_speed(&self) -> Option<f64> {
        Some(50.0 / 3.6)
    }
    fn name(&self) -> String {
        format!("{} (brush model)", self.p.name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn truck() -> BrushTire {
        let text = include_str!("../../../examples/truck_315_80R22.5.toml");
        BrushTire::from_toml(text, "truck").expect("params")
    }

    fn op(fz: f64, alpha: f64) -> OperatingPoint {
        OperatingPoint {
            fz,
            kappa: 0.0,
            alpha,
            gamma: 0.0,
            phit: 0.0,
            vx: 0.0,
            p: 0.0,
        }
    }

    /// The example tyre with a pressure-blind carcass that only shifts and twists (no
    /// per-pascal shares, no string bending): the carcass of the tests that check the twist
    /// against a brute-force solution.
    fn shifted_only() -> BrushTire {
        let mut t = truck();
        t.p.carcass_lateral_stiffness_n_per_m = Some(1.0e6);
        t.p.carcass_lateral_stiffness_per_pa = 0.0;
        t.p.carcass_torsional_stiffness_nm_per_rad = Some(1.5e5);
        t.p.carcass_torsional_stiffness_per_pa = 0.0;
        t.p.carcass_relaxation_length_m = None;
        t
    }

    /// The rigid-carcass, parabolic-pressure brush without speed effects (Fiala).
    fn fiala() -> BrushTire {
        let mut t = shifted_only();
        t.p.carcass_lateral_stiffness_n_per_m = None;
        t.p.carcass_torsional_stiffness_nm_per_rad = None;
        t.p.vertical_stiffness_per_speed_s_per_m = 0.0;
        t.p.pressure_distribution = PressureShape::Parabolic;
        t
    }

    /// Pacejka's closed forms for the parabolic brush (3.35 with 3.41, 3.38), pure side slip:
    /// |Fy| = mu Fz (3 phi - 3 phi^2 + phi^3), Mz = mu Fz a phi (1 - phi)^3 / ... for
    /// phi = theta |sigma_y| < 1, theta = 2 c a^2 / (3 mu Fz); full sliding beyond.
    fn closed_form(c: f64, a: f64, mu: f64, fz: f64, sy: f64) -> (f64, f64) {
        let theta = 2.0 * c * a * a / (3.0 * mu * fz);
        let phi = theta * sy.abs();
        if phi >= 1.0 {
            return (-mu * fz * sy.signum(), 0.0);
        }
        let f = mu * fz * (3.0 * phi - 3.0 * phi * phi + phi * phi * phi);
        let m = mu * fz * a * theta * sy * (1.0 - 3.0 * phi + 3.0 * phi * phi - phi * phi * phi);
        (-f * sy.signum(), m)
    }

    /// The tread elements reproduce the closed forms to 1e-3 of the peaks with 100 elements and
    /// 1e-5 with 1000 (the element where sliding starts is the error; adhesion is integrated
    /// exactly), the cornering stiffness 2 c a^2 and the trail a / 3 exactly; zero slip gives
    /// zero force; Fy and Mz are odd in slip.
    #[test]
    fn elements_reduce_to_the_closed_forms() {
        for n in [100, 1000] {
            let mut t = fiala();
            t.p.elements = n;
            let fz = 40_000.0;
            let s0 = t.state(&op(fz, 0.0));
            assert_eq!((s0.fy, s0.mz), (0.0, 0.0));
            let (a, mu) = (s0.half_length, s0.friction);
            let c = t.p.tread_lateral_stiffness_n_per_m2;
            let tol = if n == 100 { 1e-3 } else { 1e-5 };
            let mut worst: f64 = 0.0;
            for k in 0..=60 {
                let alpha = (0.2 * k as f64).to_radians();
                let s = t.state(&op(fz, alpha));
                let (fy, mz) = closed_form(c, a, mu, fz, alpha.tan());
                worst = worst
                    .max((s.fy - fy).abs() / (mu * fz))
                    .max((s.mz - mz).abs() / (mu * fz * a * 0.1));
                let n_ = t.state(&op(fz, -alpha));
                assert!((s.fy + n_.fy).abs() < 1e-9 * fz && (s.mz + n_.mz).abs() < 1e-9 * fz);
            }
            assert!(worst < tol, "{n} elements: {worst}");
            let h = 1e-7;
            let slope = -t.state(&op(fz, h)).fy / h.tan();
            assert!((slope - 2.0 * c * a * a).abs() < 1e-9 * slope);
            assert!((t.state(&op(fz, h)).trail - a / 3.0).abs() < 1e-9 * a);
        }
    }

    /// The trapezoidal pressure keeps the zero-slip stiffness and trail (no element slides
    /// there) and the full-sliding force mu Fz, and gives another curve in between.
    #[test]
    fn trapezoidal_pressure_keeps_the_invariants() {
        let (par, mut tra) = (fiala(), fiala());
        tra.p.pressure_distribution = PressureShape::Trapezoidal;
        let fz = 40_000.0;
        let h = 1e-7;
        let (p0, t0) = (par.state(&op(fz, h)), tra.state(&op(fz, h)));
        assert!((p0.fy - t0.fy).abs() < 1e-9 * p0.fy.abs() && (p0.trail - t0.trail).abs() < 1e-9);
        let slide = 20f64.to_radians();
        let mu = tra.state(&op(fz, slide)).friction;
        assert!((tra.state(&op(fz, slide)).fy.abs() - mu * fz).abs() < 1e-3 * fz);
        let mid = 3f64.to_radians();
        assert!((par.state(&op(fz, mid)).fy - tra.state(&op(fz, mid)).fy).abs() > 1e-3 * fz);
        // the shape follows load and pressure: the file's ramp at the nominal point, flatter
        // under more load, rounder at more pressure
        let rho = |fz: f64, p: f64| fz / tra.vertical_stiffness(p);
        let (p0, f0) = (tra.p.nominal_pressure_pa, tra.p.nominal_load_n);
        assert!((tra.ramp_fraction(rho(f0, p0)) - tra.p.trapezoid_ramp_fraction).abs() < 1e-12);
        assert!(tra.ramp_fraction(rho(1.5 * f0, p0)) < tra.p.trapezoid_ramp_fraction);
        assert!(tra.ramp_fraction(rho(f0, 1.5 * p0)) > tra.p.trapezoid_ramp_fraction);
    }

    /// The carcass: its twist under Mz lowers the cornering stiffness to C / (1 + C a / (3
    /// c_psi)) (Pacejka's compliance in series); the lateral shift v = Fy / c_cy puts the load
    /// off the wheel plane, Mx = Fz v; the relaxation length is C / c_cy, and the transient
    /// reaches 1 - 1/e of the steady force after one relaxation length.
    #[test]
    fn carcass_compliance_and_relaxation() {
        let t = shifted_only();
        let k_psi = t.p.carcass_torsional_stiffness_nm_per_rad.expect("c_psi");
        let c_cy = t.p.carcass_lateral_stiffness_n_per_m.expect("c_cy");
        let fz = 40_000.0;
        let h = 1e-6;
        let s = t.state(&op(fz, h));
        let a = s.half_length;
        let c = 2.0 * t.p.tread_lateral_stiffness_n_per_m2 * a * a;
        let want = c / (1.0 + c * a / (3.0 * k_psi));
        assert!((-s.fy / h - want).abs() < 1e-6 * want, "{} vs {want}", -s.fy / h);
        let o = t.evaluate(&op(fz, h)).expect("eval");
        assert!((-o.kya - want).abs() < 1e-9 * want);
        let big = t.state(&op(fz, 4f64.to_radians()));
        assert!((big.mx - fz * big.fy / c_cy).abs() < 1e-9 * big.mx.abs() && big.mx < 0.0);
        assert!(big.effective_alpha < 4f64.to_radians());
        // the twist's fast solution (coarse Newton, one full pass, a first-order correction)
        // against a brute-force one: bisection on g with the rigid carcass's full contact
        let mut rigid = t.clone();
        rigid.p.carcass_torsional_stiffness_nm_per_rad = None;
        rigid.p.carcass_lateral_stiffness_n_per_m = None;
        for (deg, kappa) in [(0.5, 0.0), (2.0, 0.0), (4.0, -0.03), (7.0, 0.05), (12.0, 0.0)] {
            let o = OperatingPoint {
                kappa,
                vx: 20.0,
                ..op(fz, f64::to_radians(deg))
            };
            let g = |x: f64| x - o.alpha + rigid.state(&OperatingPoint { alpha: x, ..o }).mz / k_psi;
            let (mut lo, mut hi) = (0.0, o.alpha);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if g(mid) > 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let want = rigid.state(&OperatingPoint {
                alpha: 0.5 * (lo + hi),
                ..o
            });
            let got = t.state(&o);
            let peak = 0.8 * fz;
            assert!((got.fy - want.fy).abs() < 1e-7 * peak, "{deg}: Fy {} vs {}", got.fy, want.fy);
            assert!((got.fx - want.fx).abs() < 1e-7 * peak, "{deg}: Fx {} vs {}", got.fx, want.fx);
            let mz_contact = got.mz + got.lateral_shift * got.fx;
            assert!(
                (mz_contact - want.mz).abs() < 1e-7 * peak * a,
                "{deg}: Mz {mz_contact} vs {}",
                want.mz
            );
        }
        // the twist is solved: alpha_e = alpha - Mz_contact / c_psi (Mz without the v Fx arm)
        for (deg, kappa) in [(1.0, 0.0), (4.0, 0.0), (8.0, 0.0), (4.0, -0.03)] {
            let o = OperatingPoint {
                kappa,
                vx: 20.0,
                ..op(fz, f64::to_radians(deg))
            };
            let st = t.state(&o);
            let g = st.effective_alpha - o.alpha + (st.mz + st.lateral_shift * st.fx) / k_psi;
            assert!(g.abs() < 1e-9, "{deg} deg: {g}");
        }
        // the string model's relaxation length: the tyre's cornering stiffness over c_cy
        assert!(
            (o.sigmay - want / c_cy).abs() < 1e-12 && o.sigmay > 0.1 && o.sigmay < 2.0,
            "{}",
            o.sigmay
        );
        let step = OperatingPoint {
            vx: 10.0,
            ..op(fz, 1f64.to_radians())
        };
        let sigma = t.evaluate(&step).expect("e").sigmay;
        let f = lateral_transient(&t, &step, &[0.0, sigma, 20.0 * sigma]);
        let steady = t.state(&step).fy;
        assert_eq!(f[0], 0.0);
        assert!((f[2] - steady).abs() < 1e-6 * steady.abs());
        // below 4 deg the force is nearly linear in slip: 1 - 1/e of the slip gives about that
        assert!((f[1] / steady - (1.0 - (-1f64).exp())).abs() < 0.02, "{}", f[1] / steady);
    }

    /// The truck-tyre cornering study's trends on the example tyre, at its loads (26.7 / 40 /
    /// 53.4 kN), pressures (427.5 / 848.1 / 1272 kPa) and speeds (10 / 50 / 100 km/h): vertical
    /// stiffness linear in pressure and independent of load; the contact area growing
    /// non-linearly with load and falling with pressure; Fy linear below 4 deg (Fig. 12); the
    /// cornering stiffness, the 0-2 deg slope as the study takes it, rising with pressure at
    /// the nominal and high loads (Fig. 14 at 100 km/h: the carcass's pressure-dependent
    /// stiffnesses); about 31 kN at most at 40 kN and about 33 kN at 53.4 kN, both at 10 km/h
    /// (Figs. 13 and 12), and about 25 kN at 12 deg and 100 km/h (Fig. 13), from one friction
    /// law falling with contact pressure (a Coulomb road gave 41.7 kN at 53.4 kN); Fy linear to
    /// 4 deg at 26.7 kN, Fy(4 deg) / Fy(2 deg) at least 1.7 (was 1.688);
    /// higher speed lowering Fy at small slip and where it slides;
    /// Mz peaking between 2 and 4 deg and falling after, growing with load (Fig. 15), falling
    /// with speed (Fig. 16) and with pressure (Fig. 17).
    #[test]
    fn truck_study_trends() {
        let t = truck();
        let k = |p: f64| t.vertical_stiffness(p);
        assert!(((k(848.1e3) - k(427.5e3)) / (848.1e3 - 427.5e3) - (k(1272e3) - k(848.1e3)) / (1272e3 - 848.1e3)).abs() < 1e-9);
        let area = |fz: f64, p: f64| t.state(&OperatingPoint { p, ..op(fz, 0.0) }).area;
        let (a1, a2, a3) = (area(11.3e3, 848.1e3), area(22.5e3, 848.1e3), area(45e3, 848.1e3));
        assert!(a2 > a1 && a3 > a2 && (a3 / a1) < 45.0 / 11.3, "non-linear growth with load");
        assert!(area(22.5e3, 427.5e3) > area(22.5e3, 848.1e3) && area(22.5e3, 1272e3) < area(22.5e3, 848.1e3));
        let at = |fz: f64, p: f64, kph: f64, deg: f64| {
            t.state(&OperatingPoint {
                p,
                vx: kph / 3.6,
                ..op(fz, deg.to_radians())
            })
        };
        // "linear below 4 deg": the secant to 4 deg within 22 % of the initial slope (the
        // light load, which saturates first: 20.0 %)
        for fz in [26.7e3, 40e3, 53.4e3] {
            let s0 = -at(fz, 848.1e3, 50.0, 0.1).fy / 0.1;
            let s4 = -at(fz, 848.1e3, 50.0, 4.0).fy / 4.0;
            assert!(s4 > 0.78 * s0 && s4 < 1.02 * s0, "{fz}: {s4} vs {s0}");
        }
        // the cornering stiffness (0-2 deg) rises with pressure at 40 and 53.4 kN; at 26.7 kN
        // it levels off (the tread's share, 2 c_py a^2, falls with the shorter contact: at light
        // loads real tyres lose cornering stiffness with pressure, as Pacejka 2012 ch. 3 notes)
        let slope = |fz: f64, p: f64| -at(fz, p, 100.0, 2.0).fy / 2.0;
        for fz in [40e3, 53.4e3] {
            let (lo, mid, hi) = (slope(fz, 427.5e3), slope(fz, 848.1e3), slope(fz, 1272e3));
            assert!(mid > 1.1 * lo && hi > mid, "{fz}: {lo} {mid} {hi} N/deg");
        }
        assert!(slope(26.7e3, 848.1e3) > slope(26.7e3, 427.5e3));
        // the forces the study reports, within 5 %
        let fmax = |fz: f64, kph: f64| (0..=240).map(|i| -at(fz, 848.1e3, kph, i as f64 * 0.05).fy).fold(0.0, f64::max);
        let near = |got: f64, want: f64| (got / want - 1.0).abs() < 0.05;
        assert!(near(fmax(40e3, 10.0), 31e3), "{}", fmax(40e3, 10.0));
        assert!(near(fmax(53.4e3, 10.0), 33e3), "{}", fmax(53.4e3, 10.0));
        assert!(
            near(-at(40e3, 848.1e3, 100.0, 12.0).fy, 25e3),
            "{}",
            at(40e3, 848.1e3, 100.0, 12.0).fy
        );
        let ratio = at(26.7e3, 848.1e3, 50.0, 4.0).fy / at(26.7e3, 848.1e3, 50.0, 2.0).fy;
        assert!(ratio >= 1.7, "Fy(4) / Fy(2) at 26.7 kN: {ratio}");
        for deg in [2.0, 6.0, 12.0] {
            let f = |fz: f64| -at(fz, 848.1e3, 50.0, deg).fy;
            assert!(f(26.7e3) < f(40e3) && f(40e3) < f(53.4e3), "Fy rises with load at {deg} deg");
        }
        let mz_peak = |fz: f64, p: f64, kph: f64| {
            (0..=120)
                .map(|i| i as f64 * 0.1)
                .map(|d| (d, at(fz, p, kph, d).mz))
                .fold((0.0, f64::MIN), |b, x| if x.1 > b.1 { x } else { b })
        };
        for fz in [26.7e3, 40e3, 53.4e3] {
            let (am, m) = mz_peak(fz, 848.1e3, 50.0);
            assert!((2.0..=4.05).contains(&am), "{fz}: Mz peaks at {am} deg");
            assert!(at(fz, 848.1e3, 50.0, 10.0).mz < 0.6 * m, "{fz}: and falls after");
        }
        let m848 = mz_peak(40e3, 848.1e3, 50.0).1;
        assert!(
            mz_peak(53.4e3, 848.1e3, 50.0).1 > m848 && mz_peak(26.7e3, 848.1e3, 50.0).1 < m848,
            "Mz grows with load"
        );
        assert!(
            mz_peak(40e3, 848.1e3, 100.0).1 < mz_peak(40e3, 848.1e3, 10.0).1,
            "Mz falls with speed"
        );
        assert!(
            mz_peak(40e3, 1272e3, 100.0).1 < mz_peak(40e3, 848.1e3, 100.0).1
                && mz_peak(40e3, 848.1e3, 100.0).1 < mz_peak(40e3, 427.5e3, 100.0).1,
            "Mz falls with pressure"
        );
        let fy = |kph: f64, d: f64| at(53.4e3, 848.1e3, kph, d).fy.abs();
        assert!(fy(100.0, 12.0) < fy(10.0, 12.0), "speed lowers the sliding force");
        assert!(fy(100.0, 1.0) < fy(10.0, 1.0), "and the force at small slip");
    }

    /// The carcass's stiffnesses follow the pressure (structure plus pressure times the
    /// per-pascal share), the string's bending softens the cornering stiffness exactly as
    /// C_t / (1 + C_t a / (3 c_psi) + C_t / (c_cy sigma_c)) at zero slip, and the solved slip
    /// satisfies alpha_e = alpha - Mz_contact / c_psi + Fy / (c_cy sigma_c).
    #[test]
    fn pressure_dependent_carcass() {
        let t = truck();
        let (cy, cpsi) = t.carcass(848.1e3);
        assert!((cy.expect("c_cy") - (1.0e5 + 1.2 * 848.1e3)).abs() < 1e-6);
        assert!((cpsi.expect("c_psi") - (1.0e5 + 0.15 * 848.1e3)).abs() < 1e-6);
        assert!(t.carcass(1272e3).0 > t.carcass(427.5e3).0);
        let sc = t.p.carcass_relaxation_length_m.expect("sigma_c");
        for p in [427.5e3, 848.1e3, 1272e3] {
            let h = 1e-6;
            let o = OperatingPoint { p, ..op(40e3, h) };
            let s = t.state(&o);
            let a = s.half_length;
            let ct = 2.0 * t.p.tread_lateral_stiffness_n_per_m2 * a * a;
            let (cy, cpsi) = t.carcass(p);
            let want = ct / (1.0 + ct * a / (3.0 * cpsi.expect("c_psi")) + ct / (cy.expect("c_cy") * sc));
            assert!((-s.fy / h - want).abs() < 1e-6 * want, "{p}: {} vs {want}", -s.fy / h);
            assert!((t.cornering_stiffness(a, p) - want).abs() < 1e-9 * want);
            for deg in [1.0, 4.0, 9.0] {
                let o = OperatingPoint {
                    p,
                    vx: 20.0,
                    ..op(40e3, f64::to_radians(deg))
                };
                let st = t.state(&o);
                let mz_contact = st.mz + st.lateral_shift * st.fx;
                let g = st.effective_alpha - o.alpha + mz_contact / cpsi.expect("c_psi") - st.fy / (cy.expect("c_cy") * sc);
                assert!(g.abs() < 1e-9, "{p} Pa, {deg} deg: {g}");
            }
        }
        // without the per-pascal shares and the string length: the old, pressure-blind carcass
        let mut old = t.clone();
        old.p.carcass_lateral_stiffness_per_pa = 0.0;
        old.p.carcass_torsional_stiffness_per_pa = 0.0;
        old.p.carcass_relaxation_length_m = None;
        assert_eq!(old.carcass(427.5e3), old.carcass(1272e3));
    }

    #[test]
    fn bad_parameters_are_named() {
        let text = include_str!("../../../examples/truck_315_80R22.5.toml");
        for (from, to, key) in [
            ("elements = 100", "elements = 2", "elements"),
            (
                "trapezoid_ramp_fraction = 0.3",
                "trapezoid_ramp_fraction = 1.5",
                "trapezoid_ramp_fraction",
            ),
            (
                "carcass_lateral_stiffness_n_per_m = 1.0e5",
                "carcass_lateral_stiffness_n_per_m = -1.0",
                "carcass_lateral_stiffness_n_per_m",
            ),
        ] {
            assert!(text.contains(from), "{from}");
            let e = BrushTire::from_toml(&text.replace(from, to), "t.toml").expect_err(key).to_string();
            assert!(e.contains(key) && e.contains("t.toml"), "{e}");
        }
    }
}
