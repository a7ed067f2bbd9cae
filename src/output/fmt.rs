//! Number formatting exactly as ESyS's C++ streams print it.
//!
//! ESyS writes most numbers with `std::ostream << double` at the default precision 6, which is
//! printf's `%g` (shortest of `%e`/`%f`, trailing zeros removed), and interaction SUMs and wall
//! RAW_SERIES with `%.10e` (dossier §6.3). Rust has neither, so both are written here from the C
//! standard's definition of `%g`: with exponent X of the `%e` form and precision P, use `%f` with
//! P-1-X decimals when P > X >= -4, else `%e` with P-1 decimals; then drop trailing zeros.

/// `%.{prec}g` as glibc prints it (also `ostream << x` with `setprecision(prec)`).
pub fn fmt_g(x: f64, prec: usize) -> String {
    let p = prec.max(1);
    if !x.is_finite() {
        return non_finite(x);
    }
    if x == 0.0 {
        return if x.is_sign_negative() {
            "-0".into()
        } else {
            "0".into()
        };
    }
    let sci = format!("{:.*e}", p - 1, x);
    let (mant, exp) = sci
        .split_once('e')
        .expect("Rust {:e} always has an exponent");
    let exp: i32 = exp.parse().expect("exponent is an integer");
    if exp < -4 || exp >= p as i32 {
        format!("{}{}", strip_zeros(mant), exp_suffix(exp))
    } else {
        let decimals = (p as i32 - 1 - exp).max(0) as usize;
        strip_zeros(&format!("{:.*}", decimals, x)).to_string()
    }
}

/// The default `ostream << double` (precision 6).
pub fn g6(x: f64) -> String {
    fmt_g(x, 6)
}

/// `%.{prec}e` as C prints it: at least two exponent digits with a sign (`1.5e+02`).
pub fn fmt_e(x: f64, prec: usize) -> String {
    if !x.is_finite() {
        return non_finite(x);
    }
    let sci = format!("{:.*e}", prec, x);
    let (mant, exp) = sci
        .split_once('e')
        .expect("Rust {:e} always has an exponent");
    let exp: i32 = exp.parse().expect("exponent is an integer");
    format!("{}{}", mant, exp_suffix(exp))
}

fn exp_suffix(exp: i32) -> String {
    format!("e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs())
}

fn strip_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

fn non_finite(x: f64) -> String {
    if x.is_nan() {
        if x.is_sign_negative() {
            "-nan".into()
        } else {
            "nan".into()
        }
    } else if x > 0.0 {
        "inf".into()
    } else {
        "-inf".into()
    }
}

/// A vector as ESyS prints `Vec3`: components separated by one space.
pub fn vec_g(v: &crate::math::Vec3, prec: usize) -> String {
    format!(
        "{} {} {}",
        fmt_g(v.x, prec),
        fmt_g(v.y, prec),
        fmt_g(v.z, prec)
    )
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // values printed by ESyS, not constants
mod tests {
    use super::*;

    #[test]
    fn g_matches_printf() {
        // Values and expected strings from real ESyS output files (dossier §6.3) and printf.
        assert_eq!(g6(80.7498_f64), "80.7498");
        assert_eq!(g6(-1.18440946e-06), "-1.18441e-06");
        assert_eq!(g6(0.0), "0");
        assert_eq!(g6(1.0), "1");
        assert_eq!(g6(100000.0), "100000");
        assert_eq!(g6(1000000.0), "1e+06");
        assert_eq!(g6(0.0001), "0.0001");
        assert_eq!(g6(0.00001), "1e-05");
        assert_eq!(g6(211.190_000_1), "211.19");
        assert_eq!(g6(-0.000509596937), "-0.000509597");
        assert_eq!(fmt_g(0.523598775598, 9), "0.523598776");
        assert_eq!(g6(9.999995), "10");
        assert_eq!(g6(f64::NAN), "nan");
    }

    #[test]
    fn e_matches_printf() {
        assert_eq!(fmt_e(124.06012615, 10), "1.2406012615e+02");
        assert_eq!(fmt_e(0.0, 10), "0.0000000000e+00");
        assert_eq!(fmt_e(-1.5e-300, 2), "-1.50e-300");
    }
}
