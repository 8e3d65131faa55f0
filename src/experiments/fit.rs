//! Fitted exponents and medians of measurements (`f64`: timings and sizes of generated
//! inputs, never geometry).

/// Least-squares slope of `y` against `x`; `None` for fewer than two points or when every
/// `x` is the same.
pub fn slope(points: &[(f64, f64)]) -> Option<f64> {
    if points.len() < 2 {
        return None;
    }
    let k = points.len() as f64;
    let mx = points.iter().map(|q| q.0).sum::<f64>() / k;
    let my = points.iter().map(|q| q.1).sum::<f64>() / k;
    let sxx: f64 = points.iter().map(|q| (q.0 - mx) * (q.0 - mx)).sum();
    let sxy: f64 = points.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// Least-squares slope of `ln y` against `ln x` over the points with positive coordinates:
/// the exponent `e` of a fit `y ≈ c·xᵉ`.
///
/// ```
/// use apart::experiments::fit::fitted_exponent;
/// let cubes: Vec<(f64, f64)> = (1..6).map(|x| (x as f64, (x * x * x) as f64)).collect();
/// assert!((fitted_exponent(&cubes).unwrap() - 3.0).abs() < 1e-9);
/// assert_eq!(fitted_exponent(&[(1.0, 1.0)]), None);
/// ```
pub fn fitted_exponent(points: &[(f64, f64)]) -> Option<f64> {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    slope(&logs)
}

/// The median of measurements (the upper one of an even count); `None` when there are none.
pub fn median(mut v: Vec<f64>) -> Option<f64> {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied()
}
