//! The value references of the last fmi2GetReal and of the last fmi2SetReal, resolved into
//! runs: a master asks for the same variables at every communication step, so a call with
//! the same array as the previous one skips the per-value lookups and, for a set in the same
//! state as before, the settability checks. A call with another array resolves it afresh
//! (with the errors naming the offending value reference) and keeps it instead.

use crate::state::State;

/// `n` value references from position `k` of the array, elements of one vector (one
/// variable when `n` is 1), the first of them the variable `var` of the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Run {
    pub var: usize,
    pub k: usize,
    pub n: usize,
}

/// One resolved value-reference array.
#[derive(Default)]
pub(crate) struct Resolved {
    vrs: Vec<u32>,
    runs: Vec<Run>,
    /// A set's runs were all found settable in this state (`None`: not checked yet).
    pub settable_in: Option<State>,
}

impl Resolved {
    /// The longest array kept after its call: a longer one is resolved for its call only.
    pub const MAX_KEPT: usize = 1 << 12;

    /// Whether `vrs` is the array resolved last (an empty one never is).
    #[inline]
    pub fn is(&self, vrs: &[u32]) -> bool {
        !self.runs.is_empty() && self.vrs.as_slice() == vrs
    }

    /// Resolves `vrs` into runs: `next(k)` is the run starting at position `k` (or why its
    /// value reference is refused). On an error nothing stays resolved.
    pub fn resolve(
        &mut self,
        vrs: &[u32],
        mut next: impl FnMut(usize) -> Result<Run, String>,
    ) -> Result<(), String> {
        self.clear();
        let mut k = 0;
        while k < vrs.len() {
            match next(k) {
                Ok(r) => {
                    debug_assert!(r.k == k && r.n >= 1);
                    self.runs.push(r);
                    k += r.n;
                }
                Err(e) => {
                    self.clear();
                    return Err(e);
                }
            }
        }
        self.vrs.extend_from_slice(vrs);
        Ok(())
    }

    #[inline]
    pub fn runs(&self) -> &[Run] {
        &self.runs
    }

    /// After the call: forgets an array longer than [`Resolved::MAX_KEPT`], memory included.
    #[inline]
    pub fn bound(&mut self) {
        if self.vrs.len() > Self::MAX_KEPT {
            *self = Resolved::default();
        }
    }

    fn clear(&mut self) {
        self.vrs.clear();
        self.runs.clear();
        self.settable_in = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs of 3 and 1 over [10, 11, 12, 20]: a repeated array is recognised, another or a
    /// shorter one is not, and a refused value reference leaves nothing resolved.
    #[test]
    fn resolves_once_and_forgets_on_error() {
        let vrs = [10, 11, 12, 20];
        let mut r = Resolved::default();
        assert!(!r.is(&vrs));
        r.resolve(&vrs, |k| {
            Ok(Run {
                var: k,
                k,
                n: if k == 0 { 3 } else { 1 },
            })
        })
        .unwrap();
        assert!(r.is(&vrs));
        assert!(!r.is(&vrs[..3]));
        assert!(!r.is(&[10, 11, 12, 21]));
        assert_eq!(
            r.runs(),
            &[Run { var: 0, k: 0, n: 3 }, Run { var: 3, k: 3, n: 1 }]
        );
        r.settable_in = Some(State::StepComplete);
        let e = r.resolve(&vrs, |k| {
            if k == 0 {
                Ok(Run { var: 0, k, n: 3 })
            } else {
                Err("no".into())
            }
        });
        assert_eq!(e, Err("no".to_string()));
        assert!(!r.is(&vrs));
        assert!(r.runs().is_empty());
        assert_eq!(r.settable_in, None);
        assert!(!r.is(&[]));
    }

    /// An array longer than MAX_KEPT is not kept after its call.
    #[test]
    fn long_arrays_are_not_kept() {
        let vrs: Vec<u32> = (0..Resolved::MAX_KEPT as u32 + 1).collect();
        let mut r = Resolved::default();
        r.resolve(&vrs, |k| Ok(Run { var: k, k, n: 1 })).unwrap();
        assert!(r.is(&vrs));
        r.bound();
        assert!(!r.is(&vrs));
        assert_eq!(r.vrs.capacity(), 0);
    }
}
