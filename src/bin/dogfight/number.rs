//! Payoffs in text output. A game's payoffs may be of any magnitude the core accepts:
//! fixed notation prints 1e300 as 301 digits and rounds -1e-300 to 0, so values outside
//! what fixed notation shows well are printed in scientific notation.

/// `x` with `digits` decimals, in scientific notation when its magnitude is at least
/// 1e9 or too small for `digits` decimals to show.
pub fn payoff(x: f64, digits: usize) -> String {
    let a = x.abs();
    if a.is_finite() && (a >= 1e9 || (a != 0.0 && a < 0.5 * 10f64.powi(-(digits as i32)))) {
        format!("{x:.digits$e}")
    } else {
        format!("{x:.digits$}")
    }
}

#[cfg(test)]
mod tests {
    use super::payoff;

    #[test]
    fn ordinary_values_keep_fixed_notation_and_the_ends_go_scientific() {
        assert_eq!(payoff(0.25, 4), "0.2500");
        assert_eq!(payoff(-3.0, 2), "-3.00");
        assert_eq!(payoff(0.0, 3), "0.000");
        assert_eq!(payoff(1e300, 3), "1.000e300");
        assert_eq!(payoff(-1e-300, 9), "-1.000000000e-300");
        assert_eq!(payoff(4e-5, 4), "4.0000e-5");
        assert_eq!(payoff(f64::INFINITY, 2), "inf");
    }
}
