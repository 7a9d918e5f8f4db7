use smcts_dogfight::solver::*;
#[test]
fn dbg() {
    let big = f64::MAX;
    let games: &[(&[f64], usize, usize)] = &[
        (&[big, -big, -big, big], 2, 2),
        (&[0.0, -big, big, big, 0.0, -big, -big, big, 0.0], 3, 3),
        (&[1e300, -1e300, 3e299, -2e300, 1e300, 0.0], 2, 3),
        (&[1e-300, -1e-300, -1e-300, 1e-300], 2, 2),
        (&[5e-324, 0.0, 0.0, 5e-324], 2, 2),
        (&[3.0, 1.0, 4.0, 1.0, 3.0, 4.0, 0.0, 0.0, 5.0], 3, 3),
    ];
    for &(a, m, n) in games { println!("{:?}", solve(a, m, n)); }
}
