//! The arc length of a planar segment by Gauss-Legendre quadrature of an order chosen in
//! advance from a proven error bound, so that one rule per piece suffices (no comparison of
//! two rules, no cubic roots).
//!
//! # The bound
//!
//! The speed of `P(u) = a u^3 + b u^2 + c u + d` in the plane is `|P'| = sqrt(X^2 + Y^2)`
//! with `X`, `Y` the real quadratics `P'_x`, `P'_y`. With the complex quadratic
//! `Z = X + iY = A u^2 + B u + C` (`A = 3 (a_x + i a_y)`, `B = 2 (b_x + i b_y)`,
//! `C = c_x + i c_y`), whose roots are `r1`, `r2`,
//!
//! `X^2 + Y^2 = Z conj(Z) = |A|^2 (u - r1) (u - r2) (u - conj r1) (u - conj r2)`,
//!
//! so the squared speed vanishes only at the `r_k` and their conjugates, and `sqrt(X^2 + Y^2)`
//! is analytic wherever they are not. On a piece `[a, b]` with middle `m` and half-width
//! `h`, map `u = m + h z`; a root at `w = (r - m) / h` lies on the Bernstein ellipse (foci
//! `-1`, `1`) of parameter `rho = alpha + sqrt(alpha^2 - 1)`, `alpha = (|w - 1| + |w + 1|) / 2`
//! its semi-major axis. Inside the ellipse `E_rho` of the nearest root (here shrunk by a
//! tenth of `rho - 1` against rounding in the roots) the integrand is analytic and, since
//! `|z| <= alpha` there,
//!
//! `|sqrt(X^2 + Y^2)| <= M = |A| h^2 (alpha + |w1|) (alpha + |w2|)`, where each `|w_k|` is
//! replaced by the semi-major axis of its own ellipse, no smaller.
//!
//! The `n`-point Gauss-Legendre rule on `[-1, 1]` then errs by at most
//! `64 M / (15 (rho^2 - 1) rho^(2n - 2))` (Trefethen, *Approximation Theory and
//! Approximation Practice*, theorem 19.3), times `h` on the piece. The order is the smallest
//! of [`ORDERS`] that keeps this within the piece's share of the tolerance; where none does,
//! the piece is split at the nearest root's real part (a near-cusp, where the speed almost
//! vanishes, then sits at a piece's end, where the ellipse grows as the square root of the
//! distance) or at its middle.
//!
//! # Limits
//!
//! Planar segments only (a 3D speed `X^2 + Y^2 + W^2` does not factor this way). A root on
//! the real line inside the segment (an exact cusp) has no ellipse: after
//! [`ARC_MAX_PIECES`] pieces the caller's other rule decides, as it does for non-finite
//! coefficients.

use super::{ARC_LENGTH_TOLERANCE, ARC_MAX_PIECES, Rule, Segment};

/// The Gauss-Legendre orders to choose from, smallest first (all even: the sums take nodes
/// two at a time).
const ORDERS: [usize; 13] = [2, 4, 6, 8, 10, 12, 16, 20, 24, 32, 40, 48, 64];
/// The exponents of `rho` that take the bound's `rho^(2n - 2)` from one order to the next
/// (`rho^2` for the first): 2, 4, 8, 16, 32, each power the square of the one before.
const STEP_POWERS: [u32; 13] = [2, 4, 4, 4, 4, 4, 8, 8, 8, 16, 16, 16, 32];
const _: () = {
    let (mut i, mut e) = (0, 0);
    while i < ORDERS.len() {
        e += STEP_POWERS[i];
        assert!(e as usize == 2 * ORDERS[i] - 2);
        i += 1;
    }
};

/// The rules of [`ORDERS`].
fn rules() -> &'static [Rule; 13] {
    static RULES: std::sync::OnceLock<[Rule; 13]> = std::sync::OnceLock::new();
    RULES.get_or_init(|| ORDERS.map(Rule::new))
}

/// A complex number `(re, im)`.
type Complex = (f64, f64);

fn mul(p: Complex, q: Complex) -> Complex {
    (p.0 * q.0 - p.1 * q.1, p.0 * q.1 + p.1 * q.0)
}

fn div(p: Complex, q: Complex) -> Complex {
    let s = q.0 * q.0 + q.1 * q.1;
    ((p.0 * q.0 + p.1 * q.1) / s, (p.1 * q.0 - p.0 * q.1) / s)
}

/// The modulus (no `hypot`: it is slow, and a square that overflows makes the segment
/// non-finite, for the other rule).
#[inline]
fn abs(p: Complex) -> f64 {
    (p.0 * p.0 + p.1 * p.1).sqrt()
}

/// The principal square root, without cancellation.
fn sqrt(p: Complex) -> Complex {
    let r = abs(p);
    if r == 0.0 {
        return (0.0, 0.0);
    }
    let t = (0.5 * (p.0.abs() + r)).sqrt();
    if p.0 >= 0.0 {
        (t, p.1 / (2.0 * t))
    } else {
        (p.1.abs() / (2.0 * t), t.copysign(p.1))
    }
}

/// Where the speed of a planar segment vanishes in the complex plane: the roots of
/// `Z = X + iY` (their conjugates are the other roots of the squared speed), and the
/// modulus of `Z`'s leading coefficient.
#[derive(Clone, Copy, Debug)]
struct SpeedRoots {
    /// `|A|` for two roots, `|B|` for one, `|C|` (the constant speed) for none.
    lead: f64,
    roots: [Complex; 2],
    count: usize,
}

impl SpeedRoots {
    /// The roots for the derivative's coefficients `d` ([`derivative`]); `None` for
    /// non-finite coefficients.
    fn of(d: &[f64; 6]) -> Option<SpeedRoots> {
        let (a, b, c) = ((d[0], d[3]), (d[1], d[4]), (d[2], d[5]));
        let zero = (0.0, 0.0);
        let found = if a == zero {
            if b == zero {
                SpeedRoots {
                    lead: abs(c),
                    roots: [zero; 2],
                    count: 0,
                }
            } else {
                let r = div(c, b);
                SpeedRoots {
                    lead: abs(b),
                    roots: [(-r.0, -r.1), zero],
                    count: 1,
                }
            }
        } else {
            // q = -(B + s sqrt(B^2 - 4AC)) / 2 with the sign that adds, then q / A and C / q.
            let bb = mul(b, b);
            let ac = mul(a, c);
            let s = sqrt((bb.0 - 4.0 * ac.0, bb.1 - 4.0 * ac.1));
            let sign = if b.0 * s.0 + b.1 * s.1 >= 0.0 {
                1.0
            } else {
                -1.0
            };
            let q = (-0.5 * (b.0 + sign * s.0), -0.5 * (b.1 + sign * s.1));
            let roots = if q == zero {
                // B = 0 and C = 0: a double root at 0.
                [zero; 2]
            } else {
                // q / A and C / q as products with the conjugates over the squared moduli.
                let (ia, iq) = (1.0 / (a.0 * a.0 + a.1 * a.1), 1.0 / (q.0 * q.0 + q.1 * q.1));
                let (r1, r2) = (mul(q, (a.0, -a.1)), mul(c, (q.0, -q.1)));
                [(r1.0 * ia, r1.1 * ia), (r2.0 * iq, r2.1 * iq)]
            };
            SpeedRoots {
                lead: abs(a),
                roots,
                count: 2,
            }
        };
        let finite = found.lead.is_finite()
            && found.roots[..found.count]
                .iter()
                .all(|r| r.0.is_finite() && r.1.is_finite());
        finite.then_some(found)
    }

    /// The bound of every order's error on the piece with middle `m` and half-width `half`
    /// as `(k, rho)`: the `n`-point rule errs by at most `k / rho^(2n - 2)`; and the
    /// nearest root's real part. `rho` is 1 (no bound) when a root is on the piece.
    fn bound(&self, m: f64, half: f64) -> (f64, f64, f64) {
        if self.count == 0 {
            // A constant speed: every rule is exact.
            return (0.0, f64::INFINITY, m);
        }
        // Each root's ellipse by its semi-major axis (the smallest is the nearest root's);
        // a root's |w| is at most its axis.
        let inv = 1.0 / half;
        let mut axes = [0.0; 2];
        let (mut alpha, mut nearest) = (f64::INFINITY, m);
        for (k, r) in self.roots[..self.count].iter().enumerate() {
            let w = ((r.0 - m) * inv, r.1 * inv);
            axes[k] = 0.5 * (abs((w.0 - 1.0, w.1)) + abs((w.0 + 1.0, w.1))).max(2.0);
            if axes[k] < alpha {
                (alpha, nearest) = (axes[k], r.0);
            }
        }
        // A margin against rounding in the roots and the ellipse.
        let rho = 1.0 + 0.9 * (alpha + (alpha * alpha - 1.0).sqrt() - 1.0);
        if !(rho > 1.0 && rho.is_finite()) {
            return (f64::INFINITY, 1.0, nearest);
        }
        let alpha = 0.5 * (rho + 1.0 / rho);
        let mut m_bound = self.lead * half.powi(self.count as i32);
        for axis in &axes[..self.count] {
            m_bound *= alpha + axis;
        }
        let k = 64.0 * m_bound * half / (15.0 * (rho * rho - 1.0));
        (k, rho, nearest)
    }
}

/// The planar derivative's coefficients `[A_x, B_x, C_x, A_y, B_y, C_y]`:
/// `P'(u) = (A_x u^2 + B_x u + C_x, A_y u^2 + B_y u + C_y)`.
fn derivative(seg: &Segment) -> [f64; 6] {
    [
        3.0 * seg.a[0],
        2.0 * seg.b[0],
        seg.c[0],
        3.0 * seg.a[1],
        2.0 * seg.b[1],
        seg.c[1],
    ]
}

/// The `rule`'s estimate of the length between local parameters `a`, `b`, the speed
/// evaluated as `sqrt(X^2 + Y^2)` from the derivative's coefficients `d`
/// (`[A_x, B_x, C_x, A_y, B_y, C_y]`), which keeps its accuracy where the speed nearly
/// vanishes.
#[inline]
fn gauss(d: &[f64; 6], rule: &Rule, a: f64, b: f64) -> f64 {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let mut acc = [0.0f64; 2];
    for (xs, ws) in rule.x.chunks_exact(2).zip(rule.w.chunks_exact(2)) {
        for k in 0..2 {
            let u = mid + half * xs[k];
            let x = (d[0] * u + d[1]) * u + d[2];
            let y = (d[3] * u + d[4]) * u + d[5];
            acc[k] += ws[k] * (x * x + y * y).sqrt();
        }
    }
    (acc[0] + acc[1]) * half
}

/// The length of a planar segment (its `z` coefficients zero) within
/// [`ARC_LENGTH_TOLERANCE`] of it by the bound of this module; `None` for a segment in 3D,
/// non-finite coefficients, or one needing more than [`ARC_MAX_PIECES`] pieces.
pub(super) fn bounded_length(seg: &Segment, stack: &mut Vec<(f64, f64)>) -> Option<f64> {
    if seg.a[2] != 0.0 || seg.b[2] != 0.0 || seg.c[2] != 0.0 {
        return None;
    }
    let d = derivative(seg);
    let roots = SpeedRoots::of(&d)?;
    let h = seg.h();
    // The chord, a lower bound of the length, sets the error allowed: if the length comes
    // out so much longer that a smaller share would have done, the sum of the bounds is
    // still checked against the length found.
    let p1 = seg.eval_local(h);
    let chord = abs((p1[0] - seg.d[0], p1[1] - seg.d[1]));
    let mut budget = ARC_LENGTH_TOLERANCE * chord;
    for _ in 0..2 {
        if !(budget > 0.0 && budget.is_finite()) {
            return None;
        }
        let (length, spent) = pieces(&roots, &d, h, budget / h, stack)?;
        if spent <= ARC_LENGTH_TOLERANCE * length {
            return Some(length);
        }
        // The chord was far shorter than the curve: try again with the length's share.
        budget = 0.5 * ARC_LENGTH_TOLERANCE * length;
    }
    None
}

/// The length and the sum of the error bounds over `[0, h]`, each piece allowed `per_unit`
/// error per unit of parameter.
fn pieces(
    roots: &SpeedRoots,
    d: &[f64; 6],
    h: f64,
    per_unit: f64,
    stack: &mut Vec<(f64, f64)>,
) -> Option<(f64, f64)> {
    let rules = rules();
    stack.clear();
    stack.push((0.0, h));
    let (mut length, mut spent, mut count) = (0.0, 0.0, 1);
    while let Some((a, b)) = stack.pop() {
        let (m, half) = (0.5 * (a + b), 0.5 * (b - a));
        let allowed = per_unit * (b - a);
        let (k, rho, nearest) = roots.bound(m, half);
        // The smallest order whose bound k / rho^(2n - 2) is within the share: the powers
        // of rho by products of its squarings, order by order.
        let mut order = None;
        if k.is_finite() && rho > 1.0 {
            let r2 = rho * rho;
            let r4 = r2 * r2;
            let r8 = r4 * r4;
            let r16 = r8 * r8;
            let r32 = r16 * r16;
            let mut power = 1.0;
            for (i, p) in STEP_POWERS.iter().enumerate() {
                power *= match p {
                    2 => r2,
                    4 => r4,
                    8 => r8,
                    16 => r16,
                    _ => r32,
                };
                if k <= allowed * power {
                    order = Some((i, k / power));
                    break;
                }
            }
        }
        if let Some((i, bound)) = order {
            length += gauss(d, &rules[i], a, b);
            spent += bound;
            continue;
        }
        // Split at the nearest root's real part when it is well inside the piece, else
        // in the middle.
        let cut = if nearest > a + 0.05 * (b - a) && nearest < b - 0.05 * (b - a) {
            nearest
        } else {
            m
        };
        count += 1;
        if count > ARC_MAX_PIECES || cut <= a || cut >= b {
            return None;
        }
        stack.push((cut, b));
        stack.push((a, cut));
    }
    Some((length, spent))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn segment(a: [f64; 2], b: [f64; 2], c: [f64; 2], h: f64) -> Segment {
        Segment {
            t0: 0.0,
            t1: h,
            a: [a[0], a[1], 0.0],
            b: [b[0], b[1], 0.0],
            c: [c[0], c[1], 0.0],
            d: [0.0, 0.0, 0.0],
        }
    }

    /// The reference length: 32-point Gauss-Legendre on pieces halved until the halves agree
    /// with the whole to 1e-16 of the segment's scale (far more work than the rule; the
    /// near-cusps get pieces that shrink towards them).
    fn brute(seg: &Segment) -> f64 {
        let d = derivative(seg);
        let g = Rule::new(32);
        let h = seg.h();
        let whole = gauss(&d, &g, 0.0, h);
        let mut stack = vec![(0.0, h, whole, 0)];
        let mut sum = 0.0;
        while let Some((a, b, est, depth)) = stack.pop() {
            let m = 0.5 * (a + b);
            let (l, r) = (gauss(&d, &g, a, m), gauss(&d, &g, m, b));
            if (l + r - est).abs() <= 1e-16 * whole || depth > 60 {
                sum += l + r;
            } else {
                stack.push((m, b, r, depth + 1));
                stack.push((a, m, l, depth + 1));
            }
        }
        sum
    }

    /// Segments with speeds of every kind: xorshift coefficients, some with a near-cusp
    /// (the derivative's quadratics nearly sharing a root).
    fn segments() -> Vec<Segment> {
        let mut s: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        (0..3000)
            .map(|i| {
                let mut v = [0.0; 6];
                v.iter_mut().for_each(|x| *x = next());
                let h = 0.2 + 2.0 * next().abs();
                if i % 3 == 0 {
                    // P' = (u - r)(p, q) + eps (e, f): a near-cusp at r in the segment.
                    let r = h * next().abs();
                    let eps = 10f64.powi(-(i % 9));
                    let (p, q) = (v[0], v[1]);
                    return segment(
                        [p / 3.0, q / 3.0],
                        [-p * r / 2.0, -q * r / 2.0],
                        [eps * v[2], eps * v[3]],
                        h,
                    );
                }
                segment([v[0], v[1]], [v[2], v[3]], [v[4], v[5]], h)
            })
            .collect()
    }

    #[test]
    fn the_squared_speed_vanishes_at_the_roots_and_their_conjugates() {
        for seg in segments() {
            let r = SpeedRoots::of(&derivative(&seg)).unwrap();
            let (a, b, c) = (
                (3.0 * seg.a[0], 3.0 * seg.a[1]),
                (2.0 * seg.b[0], 2.0 * seg.b[1]),
                (seg.c[0], seg.c[1]),
            );
            assert_eq!(r.count, 2);
            for root in &r.roots[..r.count] {
                // Z(root) = A root^2 + B root + C = 0, to rounding of its terms.
                let z = mul(*root, *root);
                let (t2, t1) = (mul(a, z), mul(b, *root));
                let sum = (t2.0 + t1.0 + c.0, t2.1 + t1.1 + c.1);
                let scale = abs(t2) + abs(t1) + abs(c);
                assert!(abs(sum) <= 1e-12 * scale, "{seg:?}: {root:?} {sum:?}");
            }
            // |Z(u)|^2 = |A|^2 |u - r1|^2 |u - r2|^2 on the real line.
            let u = 0.37 * seg.h();
            let p = seg.deriv_local(u);
            let mut prod = r.lead * r.lead;
            for root in &r.roots[..2] {
                prod *= (u - root.0).powi(2) + root.1 * root.1;
            }
            let speed2 = p[0] * p[0] + p[1] * p[1];
            assert!((prod - speed2).abs() <= 1e-9 * speed2.max(1e-12), "{seg:?}");
        }
    }

    /// The bound holds: each length is within the sum of the bounds of its pieces of the
    /// reference, and that sum within the tolerance.
    #[test]
    fn lengths_are_within_their_proven_bounds() {
        let mut stack = Vec::new();
        let mut bounded = 0;
        for seg in segments() {
            let want = brute(&seg);
            let Some(got) = bounded_length(&seg, &mut stack) else {
                continue;
            };
            bounded += 1;
            assert!(
                (got - want).abs() <= ARC_LENGTH_TOLERANCE * want,
                "{seg:?}: {got} vs {want}"
            );
            let d = derivative(&seg);
            let roots = SpeedRoots::of(&d).unwrap();
            let h = seg.h();
            let (length, spent) = pieces(&roots, &d, h, 1e-6 * want / h, &mut stack).unwrap();
            // A looser budget: the bound still holds where the error is measurable.
            assert!(
                (length - want).abs() <= spent + 1e-14 * want,
                "{seg:?}: error {} over the bound {spent}",
                (length - want).abs()
            );
        }
        // Near-cusps at 1e-8 of the scale take more than the piece budget; the rest do not.
        assert!(bounded >= 2900, "{bounded} of 3000 bounded");
    }

    /// The segment of a million-point random walk (centripetal) on which the rule this one
    /// replaced, comparing 8-, 16- and 32-point estimates, was 5.8e-10 short: they agreed
    /// while all were off. The length by mpmath's 40-digit quadrature is
    /// 0.58637550411566499.
    #[test]
    fn the_walk_segment_where_agreeing_rules_were_wrong() {
        let seg = Segment {
            t0: 380495.5384580077,
            t1: 380496.30356448895,
            a: [-0.7802844702888584, -0.7336635836334009, 0.0],
            b: [0.6267782232276508, 0.3029030816329644, 0.0],
            c: [0.4025382193427281, 0.8337198290874261, 0.0],
            d: [-146.15145, 150.302212, 0.0],
        };
        let exact = 0.586_375_504_115_665;
        let got = bounded_length(&seg, &mut Vec::new()).unwrap();
        assert!((got - exact).abs() <= 1e-14, "{got}");
    }

    #[test]
    fn lines_and_constant_speeds_are_exact() {
        let mut stack = Vec::new();
        // Constant speed 5 over 2: a straight line.
        let line = segment([0.0, 0.0], [0.0, 0.0], [3.0, 4.0], 2.0);
        let got = bounded_length(&line, &mut stack).unwrap();
        assert!((got - 10.0).abs() <= 4.0 * f64::EPSILON * 10.0, "{got}");
        // A parabola's speed is linear in u: P = (u, u^2), length over [0, 1] in closed form.
        let parabola = segment([0.0, 0.0], [0.0, 1.0], [1.0, 0.0], 1.0);
        let exact = (2.0 * 5f64.sqrt() + (2.0 + 5f64.sqrt()).ln()) / 4.0;
        let got = bounded_length(&parabola, &mut stack).unwrap();
        assert!((got - exact).abs() <= 1e-15 * exact, "{got} vs {exact}");
    }

    #[test]
    fn other_segments_go_to_the_other_rule() {
        let mut stack = Vec::new();
        let mut spatial = segment([1.0, 0.0], [0.0, 1.0], [1.0, 1.0], 1.0);
        spatial.c[2] = 0.5;
        assert_eq!(bounded_length(&spatial, &mut stack), None);
        let huge = segment([f64::MAX, 0.0], [0.0, 1.0], [1.0, 1.0], 1.0);
        assert_eq!(bounded_length(&huge, &mut stack), None);
        // An exact cusp: P' = (u - 1/2)(1, 2) vanishes inside, on the real line.
        let cusp = segment([0.0, 0.0], [0.5, 1.0], [-0.5, -1.0], 1.0);
        assert_eq!(bounded_length(&cusp, &mut stack), None);
        // Whatever the rule, the caller's length of it is right: (1/4)(sqrt 5) in all.
        let want = 0.25 * 5f64.sqrt();
        let got = super::super::segment_arc_length(&cusp);
        assert!((got - want).abs() <= 1e-11 * want, "{got} vs {want}");
    }
}
