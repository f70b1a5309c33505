use super::*;

/// A small deterministic noise source (xorshift), so the tests need no crate.
fn noise(seed: u64, n: usize) -> Vec<f64> {
    let mut x = seed.max(1);
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

fn uneven_knots(n: usize) -> Vec<f64> {
    let mut t = 0.0;
    noise(7, n)
        .iter()
        .map(|u| {
            let k = t;
            t += 0.6 + u;
            k
        })
        .collect()
}

/// Dense Gauss-Jordan inverse (test reference only).
fn inverse(mut a: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    let n = a.len();
    let mut inv: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
        .collect();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, p);
        inv.swap(c, p);
        let d = a[c][c];
        for j in 0..n {
            a[c][j] /= d;
            inv[c][j] /= d;
        }
        for i in (0..n).filter(|&i| i != c) {
            let f = a[i][c];
            for j in 0..n {
                a[i][j] -= f * a[c][j];
                inv[i][j] -= f * inv[c][j];
            }
        }
    }
    inv
}

/// The influence matrix `A = (W + lambda K)^-1 W`, `K = Q R^-1 Q^T`, formed densely.
fn dense_influence(t: &[f64], w: &[f64], lambda: f64) -> Vec<Vec<f64>> {
    let n = t.len();
    let m = n - 2;
    let h: Vec<f64> = t.windows(2).map(|p| p[1] - p[0]).collect();
    let mut q = vec![vec![0.0; m]; n];
    let mut r = vec![vec![0.0; m]; m];
    for a in 0..m {
        q[a][a] = 1.0 / h[a];
        q[a + 1][a] = -1.0 / h[a] - 1.0 / h[a + 1];
        q[a + 2][a] = 1.0 / h[a + 1];
        r[a][a] = (h[a] + h[a + 1]) / 3.0;
        if a + 1 < m {
            r[a][a + 1] = h[a + 1] / 6.0;
            r[a + 1][a] = h[a + 1] / 6.0;
        }
    }
    influence(&q, r, w, lambda)
}

/// `A = (W + lambda K)^-1 W` with `K = Q R^-1 Q^T`, from dense `Q` (n x m) and `R` (m x m).
fn influence(q: &[Vec<f64>], r: Vec<Vec<f64>>, w: &[f64], lambda: f64) -> Vec<Vec<f64>> {
    let (n, m) = (q.len(), r.len());
    let ri = inverse(r);
    let mut sys = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..n {
            let mut k = 0.0;
            for a in 0..m {
                for b in 0..m {
                    k += q[i][a] * ri[a][b] * q[j][b];
                }
            }
            sys[i][j] = lambda * k + if i == j { w[i] } else { 0.0 };
        }
    }
    let si = inverse(sys);
    (0..n)
        .map(|i| (0..n).map(|j| si[i][j] * w[j]).collect())
        .collect()
}

/// Values, df and GCV agree with the dense influence matrix, with weights, uneven knots
/// and two coordinates.
#[test]
fn banded_solve_and_trace_match_the_dense_influence_matrix() {
    let n = 12;
    let t = uneven_knots(n);
    let e = noise(3, 2 * n);
    let values: Vec<f64> = (0..n)
        .flat_map(|i| [t[i].sin() + e[2 * i], 0.3 * t[i] + e[2 * i + 1]])
        .collect();
    let w: Vec<f64> = noise(5, n).iter().map(|u| 1.0 + u).collect();
    let sys = Penalised::new(&t, &values, 2, Some(&w)).unwrap();
    for lambda in [0.0, 1e-3, 0.4, 7.0, 1e4] {
        let a = dense_influence(&t, &w, lambda);
        let (g, fit) = sys.smoothed(lambda).unwrap();
        let df: f64 = (0..n).map(|i| a[i][i]).sum();
        assert!(
            (fit.df - df).abs() < 1e-9 * n as f64,
            "df {} vs {df}",
            fit.df
        );
        let mut rss = 0.0;
        for k in 0..2 {
            for i in 0..n {
                let gi: f64 = (0..n).map(|j| a[i][j] * values[j * 2 + k]).sum();
                assert!(
                    (g[i * 2 + k] - gi).abs() < 1e-9,
                    "g[{i}][{k}] {} vs {gi}",
                    g[i * 2 + k]
                );
                rss += w[i] * (values[i * 2 + k] - gi).powi(2);
            }
        }
        assert!(
            (fit.rss - rss).abs() < 1e-9 * (1.0 + rss),
            "rss {} vs {rss}",
            fit.rss
        );
        let gcv = rss / n as f64 / (1.0 - df / n as f64).powi(2);
        if lambda > 0.0 {
            assert!(
                (fit.gcv - gcv).abs() < 1e-8 * gcv,
                "gcv {} vs {gcv}",
                fit.gcv
            );
        }
    }
}

/// lambda = 0 interpolates; a huge lambda gives the weighted least-squares line.
#[test]
fn the_limits_are_the_interpolant_and_the_weighted_line() {
    let n = 30;
    let t = uneven_knots(n);
    let e = noise(11, n);
    let values: Vec<f64> = (0..n).map(|i| (0.7 * t[i]).cos() + 0.2 * e[i]).collect();
    let w: Vec<f64> = noise(13, n).iter().map(|u| 1.5 + u).collect();
    let sys = Penalised::new(&t, &values, 1, Some(&w)).unwrap();
    let (g, fit) = sys.smoothed(0.0).unwrap();
    assert_eq!(g, values);
    assert!((fit.df - n as f64).abs() < 1e-9);
    // The weighted line through the points.
    let sw: f64 = w.iter().sum();
    let mt = t.iter().zip(&w).map(|(t, w)| t * w).sum::<f64>() / sw;
    let my = values.iter().zip(&w).map(|(y, w)| y * w).sum::<f64>() / sw;
    let sxy: f64 = (0..n).map(|i| w[i] * (t[i] - mt) * (values[i] - my)).sum();
    let sxx: f64 = (0..n).map(|i| w[i] * (t[i] - mt).powi(2)).sum();
    let slope = sxy / sxx;
    let (g, fit) = sys.smoothed(1e12 * sys.scale()).unwrap();
    for i in 0..n {
        let line = my + slope * (t[i] - mt);
        assert!((g[i] - line).abs() < 1e-6, "{i}: {} vs {line}", g[i]);
    }
    assert!((fit.df - 2.0).abs() < 1e-5, "df {}", fit.df);
}

/// df and rms targets are met to 1e-6 relative; GCV's choice is the least of its table.
#[test]
fn targets_are_met_and_gcv_is_a_minimum() {
    let n = 200;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * 0.05).collect();
    let e = noise(17, n);
    let values: Vec<f64> = (0..n).map(|i| t[i].sin() + 0.3 * e[i]).collect();
    let sys = Penalised::new(&t, &values, 1, None).unwrap();
    let (fit, _) = sys.choose(Smoothing::Df(7.3)).unwrap();
    assert!((fit.df - 7.3).abs() < 1e-6 * 7.3, "df {}", fit.df);
    let (fit, _) = sys.choose(Smoothing::Rms(0.08)).unwrap();
    assert!((fit.rms - 0.08).abs() < 1e-6 * 0.08, "rms {}", fit.rms);
    let (best, table) = sys.choose(Smoothing::Gcv).unwrap();
    assert!(table.iter().all(|e| e.gcv >= best.gcv - 1e-15), "{best:?}");
    for f in [0.9, 1.1] {
        assert!(sys.eval(best.lambda * f).unwrap().gcv >= best.gcv);
    }
    // The noise was 0.3 * uniform(-0.5, 0.5): sd 0.087; GCV's rms is near it.
    assert!(best.rms > 0.06 && best.rms < 0.1, "{best:?}");
    assert!(sys.choose(Smoothing::Rms(10.0)).is_err());
    assert!(sys.choose(Smoothing::Df(201.0)).is_err());
}

/// A curve's smoothing turns with its points: one lambda for all coordinates.
#[test]
fn smoothing_a_curve_is_rotation_invariant() {
    let n = 40;
    let t: Vec<f64> = (0..n).map(|i| i as f64).collect();
    let e = noise(19, 2 * n);
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = 0.15 * t[i];
            [a.cos() + 0.05 * e[2 * i], a.sin() + 0.05 * e[2 * i + 1]]
        })
        .collect();
    let (c, s) = (0.6f64, 0.8f64);
    let flat: Vec<f64> = pts.iter().flat_map(|p| *p).collect();
    let turned: Vec<f64> = pts
        .iter()
        .flat_map(|p| [c * p[0] - s * p[1], s * p[0] + c * p[1]])
        .collect();
    let a = Penalised::new(&t, &flat, 2, None).unwrap();
    let b = Penalised::new(&t, &turned, 2, None).unwrap();
    let (ea, _) = a.choose(Smoothing::Gcv).unwrap();
    let (eb, _) = b.choose(Smoothing::Gcv).unwrap();
    assert!(
        (ea.lambda / eb.lambda - 1.0).abs() < 1e-4,
        "{} vs {}",
        ea.lambda,
        eb.lambda
    );
    let (ga, _) = a.smoothed(ea.lambda).unwrap();
    let (gb, _) = b.smoothed(ea.lambda).unwrap();
    for i in 0..n {
        let (x, y) = (ga[2 * i], ga[2 * i + 1]);
        assert!((c * x - s * y - gb[2 * i]).abs() < 1e-12);
        assert!((s * x + c * y - gb[2 * i + 1]).abs() < 1e-12);
    }
}

#[test]
fn smoothing_parses_its_forms_and_refuses_the_rest() {
    let t = [0.0, 1.0, 2.0, 3.0];
    assert!(Penalised::new(&t, &[0.0; 4], 1, None).is_err(), "4 knots");
    let t = [0.0, 1.0, 2.0, 3.0, 4.0];
    assert!(Penalised::new(&t, &[0.0; 4], 1, None).is_err(), "4 values");
    assert!(
        Penalised::new(&t, &[0.0; 5], 1, Some(&[1.0; 4])).is_err(),
        "4 weights"
    );
    assert_eq!("lambda=0".parse(), Ok(Smoothing::Lambda(0.0)));
    assert_eq!("rms=0.5".parse(), Ok(Smoothing::Rms(0.5)));
    assert_eq!("gcv".parse(), Ok(Smoothing::Gcv));
    for bad in [
        "lambda=-1",
        "df=2",
        "rms=0",
        "df=x",
        "spline",
        "lambda=inf",
        "k=3",
    ] {
        assert!(bad.parse::<Smoothing>().is_err(), "{bad}");
    }
}

/// The closed curve's influence matrix, formed densely from the cyclic Q and R.
fn dense_influence_cyclic(t: &[f64], w: &[f64], lambda: f64) -> Vec<Vec<f64>> {
    let n = t.len() - 1;
    let h: Vec<f64> = t.windows(2).map(|p| p[1] - p[0]).collect();
    let mut q = vec![vec![0.0; n]; n];
    let mut r = vec![vec![0.0; n]; n];
    for j in 0..n {
        let p = (j + n - 1) % n;
        q[p][j] += 1.0 / h[p];
        q[j][j] += -1.0 / h[p] - 1.0 / h[j];
        q[(j + 1) % n][j] += 1.0 / h[j];
        r[j][j] += (h[p] + h[j]) / 3.0;
        r[j][(j + 1) % n] += h[j] / 6.0;
        r[(j + 1) % n][j] += h[j] / 6.0;
    }
    influence(&q, r, w, lambda)
}

/// A closed curve: the cyclic banded solve, its bordered factors and the trace agree with
/// the dense influence matrix (5, 6 and 13 points, uneven steps, weights, two coordinates);
/// a huge lambda gives the weighted mean point.
#[test]
fn closed_curves_match_the_dense_cyclic_influence_matrix() {
    for n in [5usize, 6, 13] {
        let t = uneven_knots(n + 1);
        let e = noise(23 + n as u64, 2 * n);
        let values: Vec<f64> = (0..n)
            .flat_map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                [a.cos() + 0.1 * e[2 * i], a.sin() + 0.1 * e[2 * i + 1]]
            })
            .collect();
        let w: Vec<f64> = noise(29, n).iter().map(|u| 1.0 + u).collect();
        let sys = Penalised::new_closed(&t, &values, 2, Some(&w)).unwrap();
        for lambda in [0.0, 1e-3, 0.5, 30.0] {
            let a = dense_influence_cyclic(&t, &w, lambda);
            let (g, fit) = sys.smoothed(lambda).unwrap();
            let df: f64 = (0..n).map(|i| a[i][i]).sum();
            assert!(
                (fit.df - df).abs() < 1e-9 * n as f64,
                "n {n} lambda {lambda}: df {} vs {df}",
                fit.df
            );
            for k in 0..2 {
                for i in 0..n {
                    let gi: f64 = (0..n).map(|j| a[i][j] * values[j * 2 + k]).sum();
                    assert!(
                        (g[i * 2 + k] - gi).abs() < 1e-9,
                        "n {n}: g[{i}][{k}] {} vs {gi}",
                        g[i * 2 + k]
                    );
                }
            }
        }
        let (g, fit) = sys.smoothed(1e12 * sys.scale()).unwrap();
        let sw: f64 = w.iter().sum();
        for k in 0..2 {
            let mean = (0..n).map(|i| w[i] * values[2 * i + k]).sum::<f64>() / sw;
            assert!((g[k] - mean).abs() < 1e-6, "{} vs {mean}", g[k]);
        }
        assert!((fit.df - 1.0).abs() < 1e-3, "df {}", fit.df);
    }
}
