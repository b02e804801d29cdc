//! Gaussian elimination with partial pivoting for the 5×5 acceleration system (MODEL.md §3.9).

/// Solves `a·x = b` in place (`b` becomes x). Returns `false` if a pivot is zero or not finite.
// Index loops mirror the textbook elimination; iterators would hide the row/column roles.
#[allow(clippy::needless_range_loop)]
pub fn solve5(a: &mut [[f64; 5]; 5], b: &mut [f64; 5]) -> bool {
    const N: usize = 5;
    for col in 0..N {
        let mut piv = col;
        let mut best = a[col][col].abs();
        for row in col + 1..N {
            let v = a[row][col].abs();
            if v > best {
                best = v;
                piv = row;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return false;
        }
        if piv != col {
            a.swap(piv, col);
            b.swap(piv, col);
        }
        let inv = 1.0 / a[col][col];
        for row in col + 1..N {
            let f = a[row][col] * inv;
            if f != 0.0 {
                for k in col + 1..N {
                    a[row][k] -= f * a[col][k];
                }
                b[row] -= f * b[col];
            }
        }
    }
    for col in (0..N).rev() {
        let mut s = b[col];
        for k in col + 1..N {
            s -= a[col][k] * b[k];
        }
        b[col] = s / a[col][col];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        // Zero leading pivot: fails without row exchange.
        let a0 = [
            [0.0, 2.0, 1.0, 0.0, 3.0],
            [1.0, 1.0, 0.0, 2.0, 0.0],
            [4.0, 0.0, 1.0, 1.0, 1.0],
            [0.0, 3.0, 0.0, 1.0, 2.0],
            [2.0, 1.0, 5.0, 0.0, 1.0],
        ];
        let x_true = [1.0, -2.0, 0.5, 3.0, -1.5];
        let mut b = [0.0; 5];
        for i in 0..5 {
            b[i] = (0..5).map(|j| a0[i][j] * x_true[j]).sum();
        }
        let mut a = a0;
        assert!(solve5(&mut a, &mut b));
        for i in 0..5 {
            assert!((b[i] - x_true[i]).abs() < 1e-12, "x[{i}] = {}", b[i]);
        }
    }

    #[test]
    fn reports_a_singular_system() {
        let mut a = [[1.0; 5]; 5];
        let mut b = [1.0; 5];
        assert!(!solve5(&mut a, &mut b));
    }
}
