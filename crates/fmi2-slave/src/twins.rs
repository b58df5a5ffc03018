//! Integer twins of enumerations: every Enumeration variable of causality parameter or
//! input also exists as an Integer variable `<name>_code`, so that engines which ignore
//! FMI 2.0 Enumerations can still choose every mode.
//!
//! Measured: ecos 0.7.2 ("No variable named 'switch.init' of type int registered") and
//! libcosim 0.0.6 ("FMI 2.0 Enumeration variable type not supported, variable with name
//! switch.init will be ignored") skip Enumeration variables, start values and SSV values
//! included; they do set Integer variables.
//!
//! Why not an alias (a second name with the same value reference): FMI 2.0.4 section 2.2.7
//! (`ScalarVariable`, attribute `start`) allows at most one variable of an alias set with
//! variability other than constant to have a `start` attribute, and a parameter must have one
//! (its `initial` is exact, section 2.2.7 table of causality/initial), so at most one variable
//! of an alias set can be a settable parameter. The twin is therefore its own variable with
//! its own value reference, and the FMU keeps the two consistent itself:
//!
//! - name `<name>_code` (`m[i]` -> `m_code[i]` for vectors), value reference
//!   [`CODE_VR_OFFSET`] + the enumeration's (`switch.init` 351 -> `switch.init_code` 10351), so
//!   no existing value reference moves; appended after the table's variables (the indices of
//!   the existing ones in ModelStructure stay), with the enumeration's causality,
//!   variability and initial, `min` = 1, `max` = the number of items, the enumeration's start
//!   value, and a description listing `value = item`;
//! - one storage: the twin's accessors are the enumeration's, so setting either sets the
//!   mode and getting either returns the mode in use; they cannot hold different values;
//! - the contradiction rule ([`NameSets`]): both names set to different values, each other
//!   than the start value, since instantiation or `fmi2Reset` is `fmi2Error` at the second
//!   set, naming both variables and values. Setting both to the same value (an SSV carrying
//!   the item on the enumeration and its code on the twin) and setting one of them to the
//!   start value (a master that writes every start value) are accepted.
//!
//! The FMI 3.0 front declares the twins too, as Int32 (the 3.0 type of every 2.0 Integer of
//! this layer): one table, one instance, the same value references in both fronts, at no
//! cost; FMI 3.0 tools that show enumeration items keep using the Enumeration.

use crate::model::Model;
use crate::variables::{Causality, EnumType, Table, Value, Variable};

/// Appended to an enumeration's name (before the index of a vector element).
pub const CODE_SUFFIX: &str = "_code";

/// A twin's value reference is this plus its enumeration's; the table validation refuses a
/// collision with another variable's, naming both.
pub const CODE_VR_OFFSET: u32 = 10_000;

/// The twin's name of the enumeration variable `name`: `switch.init` -> `switch.init_code`,
/// `m[2]` -> `m_code[2]`.
pub fn code_name(name: &str) -> String {
    match name.rfind('[').filter(|_| name.ends_with(']')) {
        Some(at) => format!("{}{CODE_SUFFIX}{}", &name[..at], &name[at..]),
        None => format!("{name}{CODE_SUFFIX}"),
    }
}

/// Whether `v` gets a twin: an Enumeration of causality parameter or input.
fn has_twin<M>(v: &Variable<M>) -> bool {
    matches!(v.value, Value::Enumeration { .. })
        && matches!(v.causality, Causality::Parameter | Causality::Input)
}

/// The FMU's complete variable table: `M::variables()` and, appended, the `_code` twin of
/// every Enumeration parameter and input (the module documentation). Every consumer of the
/// table (instance, both XML fronts, documentation, conformance tests) reads this one.
pub fn table<M: Model>() -> Table<M> {
    let mut table = M::variables();
    add_codes(&mut table);
    table
}

fn add_codes<M>(table: &mut Table<M>) {
    let mut twins = Vec::new();
    for (i, v) in table.vars.iter_mut().enumerate() {
        let Value::Enumeration { ty, get, set } = &v.value else {
            continue;
        };
        if !has_twin(v) {
            continue;
        }
        let pair = twins.len() as u32;
        v.twin = Some(pair);
        let value = Value::Integer {
            get: get.clone(),
            set: set.clone(),
            min: Some(1),
            max: Some(ty.items.len() as i32),
        };
        twins.push((i, value, ty.listing(" = ")));
    }
    for (i, value, items) in twins {
        let e = &table.vars[i];
        let twin = Variable {
            name: code_name(&e.name),
            value_reference: e.value_reference.saturating_add(CODE_VR_OFFSET),
            description: format!(
                "`{}` as an Integer, for engines that ignore Enumerations: {items}",
                e.name
            ),
            causality: e.causality,
            variability: e.variability,
            initial: e.initial,
            index: e.index,
            value,
            twin: e.twin,
            on_demand: e.on_demand,
        };
        table.vars.push(twin);
    }
}

/// One enumeration and its twin: which value each name was last set to since instantiation
/// or reset.
#[derive(Clone, Debug)]
struct Pair {
    /// `[enumeration, twin]`.
    names: [String; 2],
    ty: &'static EnumType,
    start: i32,
    last: [Option<i32>; 2],
}

/// The contradiction rule of the module documentation, per enumeration/twin pair.
///
/// Not part of the FMU state (`fmi2GetFMUstate` does not save it, `fmi2SetFMUstate` keeps
/// it): it records which names the environment has used since instantiation or reset, a
/// property of the calls made to this instance like its debug-logging settings, not of the
/// model; the mode itself is the model's and is saved and restored with it. Kept across a
/// restore, the record only grows until `fmi2Reset`, so no pair of contradicting sets made
/// on this instance ever passes unnoticed, whatever states were restored in between.
#[derive(Clone, Debug, Default)]
pub(crate) struct NameSets {
    pairs: Vec<Pair>,
}

impl NameSets {
    /// The pairs of `table` (from [`table`]), with the start values of `M::new()`.
    pub(crate) fn of<M: Model>(table: &Table<M>) -> NameSets {
        let mut model = M::new();
        let mut pairs: Vec<Pair> = Vec::new();
        for v in &table.vars {
            let (Some(p), Value::Enumeration { ty, get, .. }) = (v.twin, &v.value) else {
                continue;
            };
            debug_assert_eq!(p as usize, pairs.len());
            pairs.push(Pair {
                names: [v.name.clone(), code_name(&v.name)],
                ty,
                start: get(&mut model, v.index),
                last: [None, None],
            });
        }
        NameSets { pairs }
    }

    /// Before `fmi2SetInteger` sets `x` on side `code` (false: the enumeration, true: the
    /// twin) of `pair`: the error of the module documentation's rule, if it applies.
    #[inline]
    pub(crate) fn check(
        &self,
        function: &str,
        pair: u32,
        code: bool,
        x: i32,
    ) -> Result<(), String> {
        let Some(p) = self.pairs.get(pair as usize) else {
            return Ok(());
        };
        let (me, other) = (usize::from(code), usize::from(!code));
        match p.last[other] {
            Some(y) if x != p.start && y != p.start && y != x => Err(format!(
                "{function}: `{}` = {x} ({}) contradicts `{}` = {y} ({}) set before: both name \
                 the same mode; set one of them, or both to the same value (fmi2Reset forgets \
                 the earlier set)",
                p.names[me],
                p.ty.item(x).unwrap_or("?"),
                p.names[other],
                p.ty.item(y).unwrap_or("?"),
            )),
            _ => Ok(()),
        }
    }

    /// After a successful set of `x` on side `code` of `pair`.
    #[inline]
    pub(crate) fn record(&mut self, pair: u32, code: bool, x: i32) {
        if let Some(p) = self.pairs.get_mut(pair as usize) {
            p.last[usize::from(code)] = Some(x);
        }
    }

    /// `fmi2Reset`: no name has been set.
    pub(crate) fn clear(&mut self) {
        for p in &mut self.pairs {
            p.last = [None, None];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn code_names_keep_the_vector_index_last() {
        assert_eq!(code_name("switch.init"), "switch.init_code");
        assert_eq!(code_name("m[2]"), "m_code[2]");
        assert_eq!(code_name("a[1].b"), "a[1].b_code");
    }

    static TY: EnumType = EnumType {
        name: "Mode",
        description: "",
        items: &[("a", ""), ("b", ""), ("c", "")],
    };

    fn sets() -> NameSets {
        NameSets {
            pairs: vec![Pair {
                names: ["mode".into(), "mode_code".into()],
                ty: &TY,
                start: 1,
                last: [None, None],
            }],
        }
    }

    /// The rule of design.md ("Integer twins of enumerations"), case by case.
    #[test]
    fn only_two_different_non_start_values_contradict() {
        let mut s = sets();
        let set = |s: &mut NameSets, code: bool, x: i32| {
            s.check("f", 0, code, x)?;
            s.record(0, code, x);
            Ok::<(), String>(())
        };
        // One name alone: any sequence.
        set(&mut s, false, 2).unwrap();
        set(&mut s, false, 3).unwrap();
        // The other name, the same value: accepted.
        set(&mut s, true, 3).unwrap();
        // The other name, the start value: accepted (a master writing every start value).
        set(&mut s, true, 1).unwrap();
        // The enumeration was last set to 3, the twin now to 2: refused, naming both.
        let e = set(&mut s, true, 2).unwrap_err();
        assert_eq!(
            e,
            "f: `mode_code` = 2 (b) contradicts `mode` = 3 (c) set before: both name the same \
             mode; set one of them, or both to the same value (fmi2Reset forgets the earlier set)"
        );
        // Refused sets are not recorded; reset forgets the earlier ones.
        set(&mut s, true, 3).unwrap();
        s.clear();
        set(&mut s, true, 2).unwrap();
        set(&mut s, false, 1).unwrap();
        let e = set(&mut s, false, 3).unwrap_err();
        assert!(
            e.contains("`mode` = 3 (c) contradicts `mode_code` = 2 (b)"),
            "{e}"
        );
    }
}
