//! The shared check that a model computed only finite Real values (after
//! `fmi2ExitInitializationMode`, every `fmi2DoStep` and the lazy output updates): every Real
//! output, local and calculated parameter of the table, read in one pass without allocating.
//! The elements of one [`Table::reals_slice`] vector are read with one call of its slice lens,
//! the others with one lens call each (a call through the lens costs about what the test of
//! the value does, so a vector read at once is several times cheaper).

use std::ops::Range;
use std::sync::Arc;

use crate::variables::{Causality, Lens, SliceLens, Table, Value};

/// One read of the check.
enum Read<M> {
    /// Elements `range` of a vector, with one call.
    Slice {
        lens: SliceLens<M>,
        range: Range<usize>,
    },
    /// One element.
    Element { lens: Lens<M, f64>, index: usize },
}

/// The Real variables of a table that the model computes, and how to read them.
pub(crate) struct Computed<M> {
    reads: Vec<Read<M>>,
    /// Their indices in the table, for the message that names the non-finite ones.
    vars: Vec<u32>,
}

impl<M> Computed<M> {
    /// The variables of `table` that are not inputs, parameters or computed on demand
    /// ([`crate::Vars::on_demand`]: computed when read, and checked then), with consecutive
    /// elements of one [`Table::reals_slice`] vector merged into one read.
    pub(crate) fn of(table: &Table<M>) -> Self {
        let (mut reads, mut vars) = (Vec::new(), Vec::new());
        for (i, v) in table.vars.iter().enumerate() {
            let Value::Real { lens, slice, .. } = &v.value else {
                continue;
            };
            if matches!(v.causality, Causality::Input | Causality::Parameter) || v.on_demand {
                continue;
            }
            vars.push(i as u32);
            if let Some(slice) = slice {
                if let Some(Read::Slice { lens, range }) = reads.last_mut()
                    && Arc::ptr_eq(lens, slice)
                    && range.end == v.index
                {
                    range.end += 1;
                    continue;
                }
                reads.push(Read::Slice {
                    lens: slice.clone(),
                    range: v.index..v.index + 1,
                });
            } else {
                reads.push(Read::Element {
                    lens: lens.clone(),
                    index: v.index,
                });
            }
        }
        Computed { reads, vars }
    }

    /// Whether every computed value of `model` is finite (no early exit, no branch per value).
    #[inline]
    pub(crate) fn all_finite(&self, model: &mut M) -> bool {
        let mut finite = true;
        for read in &self.reads {
            finite &= match read {
                // A slice shorter than the table's validation saw counts as a failure, which
                // the message then names through the element lenses.
                Read::Slice { lens, range } => lens(model)
                    .get(range.clone())
                    .is_some_and(|values| values.iter().fold(true, |ok, x| ok & x.is_finite())),
                Read::Element { lens, index } => lens(model, *index).is_finite(),
            };
        }
        finite
    }

    /// The (table index, value) of every non-finite computed value, for the message.
    #[cold]
    pub(crate) fn non_finite(&self, table: &Table<M>, model: &mut M) -> Vec<(usize, f64)> {
        let mut bad = Vec::new();
        for &i in &self.vars {
            let v = &table.vars[i as usize];
            if let Value::Real { lens, .. } = &v.value {
                let x = *lens(model, v.index);
                if !x.is_finite() {
                    bad.push((i as usize, x));
                }
            }
        }
        bad
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct M {
        input: f64,
        y: f64,
        v: [f64; 3],
        w: [f64; 2],
        p: f64,
    }

    fn table() -> Table<M> {
        let mut t = Table::new();
        t.real(1, "input", |m: &mut M, _| &mut m.input).input();
        t.real(2, "y", |m: &mut M, _| &mut m.y).output();
        t.reals_slice(3, "v", 3, |m: &mut M| m.v.as_mut_slice())
            .output();
        t.reals_slice(6, "w", 2, |m: &mut M| m.w.as_mut_slice())
            .local();
        t.real(8, "p", |m: &mut M, _| &mut m.p).parameter();
        t
    }

    /// Reference: the table itself. Every computed Real (outputs y, v[1..3], local w[1..2];
    /// not the input or the parameter) is read, each vector with one call; a NaN or an
    /// infinity in any of them, and only in them, fails the check, and the slow path names
    /// exactly the bad ones.
    #[test]
    fn every_computed_value_is_read_vectors_at_once() {
        let t = table();
        let c = Computed::of(&t);
        assert_eq!(c.reads.len(), 3, "y, v, w");
        assert_eq!(c.vars, vec![1, 2, 3, 4, 5, 6]);
        let fresh = || M {
            input: 0.0,
            y: 0.0,
            v: [1.0; 3],
            w: [2.0; 2],
            p: 0.0,
        };
        let mut m = fresh();
        assert!(c.all_finite(&mut m));
        m.input = f64::NAN;
        m.p = f64::INFINITY;
        assert!(
            c.all_finite(&mut m),
            "inputs and parameters are not computed"
        );
        for (var, bad) in (1..=6).zip([f64::NAN, f64::INFINITY].into_iter().cycle()) {
            let mut m = fresh();
            let Value::Real { lens, .. } = &t.vars[var].value else {
                unreachable!()
            };
            *lens(&mut m, t.vars[var].index) = bad;
            assert!(!c.all_finite(&mut m), "{}", t.vars[var].name);
            let named = c.non_finite(&t, &mut m);
            assert_eq!(named.len(), 1);
            assert_eq!(named[0].0, var);
            assert!(named[0].1.to_bits() == bad.to_bits());
        }
    }
}
