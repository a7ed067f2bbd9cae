//! Experimental laws of plane-strain column collapse the paper compares with (Fig. 8), as given in
//! `../shared/research/anchors.md` §1.3: Lube et al. 2005 (PRE 72, 041301) and Lajeunesse et al.
//! 2005 (Phys. Fluids 17, 103302), with `a = Hi/Li`.

/// Lube 2005 run-out `(Lf - Li)/Li`: `1.2 a` below the regime change at a = 2.3, `1.9 a^(2/3)` above.
pub fn lube_runout(a: f64) -> f64 {
    if a < 2.3 {
        1.2 * a
    } else {
        1.9 * a.powf(2.0 / 3.0)
    }
}

/// Lajeunesse 2005 run-out: `1.8 a` for a < 3, `2.3 a^(2/3)` above.
pub fn lajeunesse_runout(a: f64) -> f64 {
    if a < 3.0 {
        1.8 * a
    } else {
        2.3 * a.powf(2.0 / 3.0)
    }
}

/// Lube 2005 deposit height `Hf/Li`: `a` for a < 1.15, `a^0.4` above.
pub fn lube_height(a: f64) -> f64 {
    if a < 1.15 {
        a
    } else {
        a.powf(0.4)
    }
}

/// Lajeunesse 2005 (2D) deposit height `Hf/Li`: `a` for a < 0.7, `a^(1/3)` above.
pub fn lajeunesse_height(a: f64) -> f64 {
    if a < 0.7 {
        a
    } else {
        a.powf(1.0 / 3.0)
    }
}

/// The two run-out laws as plot series over the aspect ratios `grid`.
pub fn runout_series(grid: &[f64]) -> Vec<super::svg::Series> {
    use super::svg::Series;
    vec![
        Series::line(
            "Lube et al. 2005",
            grid.iter().map(|&a| (a, lube_runout(a))).collect(),
        ),
        Series::dashed(
            "Lajeunesse et al. 2005",
            grid.iter().map(|&a| (a, lajeunesse_runout(a))).collect(),
        ),
    ]
}

/// The two deposit-height laws as plot series over `grid`.
pub fn height_series(grid: &[f64]) -> Vec<super::svg::Series> {
    use super::svg::Series;
    vec![
        Series::line(
            "Lube et al. 2005",
            grid.iter().map(|&a| (a, lube_height(a))).collect(),
        ),
        Series::dashed(
            "Lajeunesse et al. 2005",
            grid.iter().map(|&a| (a, lajeunesse_height(a))).collect(),
        ),
    ]
}

/// The harness band of anchors.md §1.3 for runs with rolling resistance:
/// `[0.8 Lube, 1.2 Lajeunesse]`.
pub fn runout_band(a: f64) -> (f64, f64) {
    (0.8 * lube_runout(a), 1.2 * lajeunesse_runout(a))
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn anchors_table_values() {
        // anchors.md §1.3: a = 2 -> Lube 2.40, Lajeunesse 3.60; a = 5 -> 5.56, 6.73; heights 1.32, 1.26
        assert!((lube_runout(2.0) - 2.40).abs() < 5e-3);
        assert!((lajeunesse_runout(2.0) - 3.60).abs() < 5e-3);
        assert!((lube_runout(5.0) - 5.56).abs() < 5e-3);
        assert!((lajeunesse_runout(5.0) - 6.73).abs() < 5e-3);
        assert!((lube_height(2.0) - 1.32).abs() < 5e-3);
        assert!((lajeunesse_height(2.0) - 1.26).abs() < 5e-3);
    }
}
