//! The value references of the last fmi2GetReal and of the last fmi2SetReal, resolved into
//! runs once they repeat: a master asks for the same variables at every communication step,
//! so the second call with an array resolves it and every further call with it skips the
//! per-value lookups and, for a set in the same state as before, the settability checks. A
//! call with another array is served value by value as without this (with the errors naming
//! the offending value reference), and only remembered: a master that changes its arrays
//! on every call pays a comparison and a copy of the array, not a resolution.

use crate::state::State;

/// `n` value references from position `k` of the array, elements of one vector (one
/// variable when `n` is 1), the first of them the variable `var` of the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Run {
    pub var: usize,
    pub k: usize,
    pub n: usize,
}

/// How a call's array compares with the last one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Seen {
    /// Another array (now remembered): serve it value by value.
    New,
    /// The last array again, not resolved yet: resolve it.
    Again,
    /// The last array again, resolved: serve its runs.
    Resolved,
}

/// The last array of one call, and its runs once resolved.
#[derive(Default)]
pub(crate) struct Resolved {
    vrs: Vec<u32>,
    /// Empty until resolved ([`Resolved::resolve`]).
    runs: Vec<Run>,
    /// A set's runs were all found settable in this state (`None`: not checked yet).
    pub settable_in: Option<State>,
}

impl Resolved {
    /// The longest array remembered: a longer one is served value by value every time.
    pub const MAX_KEPT: usize = 1 << 12;

    /// Compares `vrs` with the last array; remembers it when it is another (and not longer
    /// than [`Resolved::MAX_KEPT`]).
    #[inline]
    pub fn seen(&mut self, vrs: &[u32]) -> Seen {
        if !vrs.is_empty() && self.vrs.as_slice() == vrs {
            if self.runs.is_empty() {
                Seen::Again
            } else {
                Seen::Resolved
            }
        } else {
            self.runs.clear();
            self.settable_in = None;
            self.vrs.clear();
            if vrs.len() <= Self::MAX_KEPT {
                self.vrs.extend_from_slice(vrs);
            }
            Seen::New
        }
    }

    /// Resolves the remembered array into runs: `next(k)` is the run starting at position
    /// `k` (or why its value reference is refused). On an error the array is forgotten.
    pub fn resolve(
        &mut self,
        mut next: impl FnMut(usize) -> Result<Run, String>,
    ) -> Result<(), String> {
        let mut k = 0;
        while k < self.vrs.len() {
            match next(k) {
                Ok(r) => {
                    self.runs.push(r);
                    k += r.n.max(1);
                }
                Err(e) => {
                    self.forget();
                    return Err(e);
                }
            }
        }
        Ok(())
    }

    #[inline]
    pub fn runs(&self) -> &[Run] {
        &self.runs
    }

    /// Forgets the array (a call with it failed: the next one starts afresh).
    pub fn forget(&mut self) {
        self.vrs.clear();
        self.runs.clear();
        self.settable_in = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn runs(k: usize) -> Result<Run, String> {
        Ok(Run {
            var: k,
            k,
            n: if k == 0 { 3 } else { 1 },
        })
    }

    /// [10, 11, 12, 20]: new, then again (resolved into runs of 3 and 1), then served; another
    /// or a shorter array is new; a refused value reference forgets the array.
    #[test]
    fn an_array_is_resolved_when_it_repeats() {
        let vrs = [10, 11, 12, 20];
        let mut r = Resolved::default();
        assert_eq!(r.seen(&vrs), Seen::New);
        assert_eq!(r.seen(&vrs), Seen::Again);
        r.resolve(runs).unwrap();
        assert_eq!(
            r.runs(),
            &[Run { var: 0, k: 0, n: 3 }, Run { var: 3, k: 3, n: 1 }]
        );
        r.settable_in = Some(State::StepComplete);
        assert_eq!(r.seen(&vrs), Seen::Resolved);
        assert_eq!(r.settable_in, Some(State::StepComplete));
        assert_eq!(r.seen(&vrs[..3]), Seen::New);
        assert!(r.runs().is_empty());
        assert_eq!(r.settable_in, None);
        assert_eq!(r.seen(&vrs[..3]), Seen::Again);
        let refused = r.resolve(|k| if k == 0 { Err("no".into()) } else { runs(k) });
        assert_eq!(refused, Err("no".to_string()));
        assert_eq!(r.seen(&vrs[..3]), Seen::New);
        assert_eq!(r.seen(&[]), Seen::New);
        assert_eq!(r.seen(&[]), Seen::New);
    }

    /// An array longer than MAX_KEPT is never remembered.
    #[test]
    fn long_arrays_are_not_kept() {
        let vrs: Vec<u32> = (0..Resolved::MAX_KEPT as u32 + 1).collect();
        let mut r = Resolved::default();
        assert_eq!(r.seen(&vrs), Seen::New);
        assert_eq!(r.seen(&vrs), Seen::New);
        assert!(r.vrs.is_empty());
    }
}
