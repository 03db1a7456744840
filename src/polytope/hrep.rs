//! The H-representation: a polytope as a system of linear inequalities (and equalities).

use crate::linalg::dot;
use crate::num::{Sign, Q};

/// The half-space `coeffs . x <= rhs` (cdd writes this row as `rhs -coeffs`).
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Inequality {
    pub coeffs: Vec<Q>,
    pub rhs: Q,
}

impl Inequality {
    /// `coeffs . x <= rhs`.
    pub fn new(coeffs: Vec<Q>, rhs: Q) -> Inequality {
        Inequality { coeffs, rhs }
    }

    /// `coeffs . x <= rhs` from integers (convenient in tests and examples).
    pub fn from_ints(coeffs: &[i64], rhs: i64) -> Inequality {
        Inequality {
            coeffs: coeffs.iter().map(|&c| Q::from_int(c)).collect(),
            rhs: Q::from_int(rhs),
        }
    }

    /// The number of variables.
    pub fn dim(&self) -> usize {
        self.coeffs.len()
    }

    /// `coeffs . x`.
    pub fn lhs(&self, x: &[Q]) -> Q {
        dot(&self.coeffs, x)
    }

    /// `rhs - coeffs . x`: non-negative exactly when `x` satisfies the row.
    pub fn slack(&self, x: &[Q]) -> Q {
        &self.rhs - self.lhs(x)
    }

    /// The sign of the slack at `x`: `Positive` strictly inside, `Zero` on the hyperplane,
    /// `Negative` violated.
    pub fn side(&self, x: &[Q]) -> Sign {
        self.slack(x).sign()
    }

    /// Whether every coefficient is zero (the row reads `0 <= rhs`).
    pub fn is_trivial(&self) -> bool {
        self.coeffs.iter().all(Q::is_zero)
    }

    /// Whether the coefficient of variable `var` is non-zero.
    pub fn involves(&self, var: usize) -> bool {
        self.coeffs.get(var).is_some_and(|c| !c.is_zero())
    }

    /// The row multiplied by `factor` (a positive factor keeps the half-space).
    pub fn scaled(&self, factor: &Q) -> Inequality {
        Inequality {
            coeffs: self.coeffs.iter().map(|c| c * factor).collect(),
            rhs: &self.rhs * factor,
        }
    }

    /// The row with the coefficients of the variables in `drop` removed (order kept).
    pub fn without_columns(&self, drop: &[usize]) -> Inequality {
        Inequality {
            coeffs: self
                .coeffs
                .iter()
                .enumerate()
                .filter(|(i, _)| !drop.contains(i))
                .map(|(_, c)| c.clone())
                .collect(),
            rhs: self.rhs.clone(),
        }
    }
}

/// `{ x in Q^dim : every inequality holds, every equality (coeffs . x == rhs) holds }`.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct HPolytope {
    pub dim: usize,
    pub inequalities: Vec<Inequality>,
    /// cdd's `linearity` rows: `coeffs . x == rhs`.
    pub equalities: Vec<Inequality>,
}

impl HPolytope {
    /// The whole space Q^dim (no rows yet).
    pub fn new(dim: usize) -> HPolytope {
        HPolytope {
            dim,
            inequalities: Vec::new(),
            equalities: Vec::new(),
        }
    }

    /// The polytope of the given inequalities (no equalities).
    pub fn from_inequalities(dim: usize, inequalities: Vec<Inequality>) -> HPolytope {
        HPolytope {
            dim,
            inequalities,
            equalities: Vec::new(),
        }
    }

    /// Whether every row has `dim` coefficients.
    pub fn is_well_formed(&self) -> bool {
        self.inequalities
            .iter()
            .chain(&self.equalities)
            .all(|row| row.dim() == self.dim)
    }

    /// Whether `x` satisfies every inequality and every equality, exactly.
    pub fn contains(&self, x: &[Q]) -> bool {
        self.inequalities
            .iter()
            .all(|row| row.side(x) != Sign::Negative)
            && self.equalities.iter().all(|row| row.side(x) == Sign::Zero)
    }

    /// The number of rows (inequalities and equalities).
    pub fn num_rows(&self) -> usize {
        self.inequalities.len() + self.equalities.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slack_and_side_of_a_row() {
        let row = Inequality::from_ints(&[1, 2], 4);
        let inside = [Q::from_int(1), Q::from_int(1)];
        let on = [Q::from_int(2), Q::from_int(1)];
        let out = [Q::from_int(3), Q::from_int(1)];
        assert_eq!(row.slack(&inside), Q::from_int(1));
        assert_eq!(row.side(&inside), Sign::Positive);
        assert_eq!(row.side(&on), Sign::Zero);
        assert_eq!(row.side(&out), Sign::Negative);
    }

    #[test]
    fn contains_checks_equalities_exactly() {
        let mut p = HPolytope::from_inequalities(2, vec![Inequality::from_ints(&[1, 0], 1)]);
        p.equalities.push(Inequality::from_ints(&[0, 1], 0));
        assert!(p.contains(&[Q::zero(), Q::zero()]));
        assert!(!p.contains(&[Q::zero(), Q::one()]));
        assert!(!p.contains(&[Q::from_int(2), Q::zero()]));
    }

    #[test]
    fn dropping_columns_keeps_order() {
        let row = Inequality::from_ints(&[1, 2, 3, 4], 5);
        assert_eq!(
            row.without_columns(&[0, 2]),
            Inequality::from_ints(&[2, 4], 5)
        );
    }
}
