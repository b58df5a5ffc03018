//! The variable table: the single source of truth of an FMU's interface (FMI 2.0.4 section
//! 2.2.7, `ScalarVariable`).
//!
//! Each [`Variable`] carries its name, value reference, type, causality, variability,
//! initial, unit, bounds and description, plus a *lens* into the model (a function returning
//! a mutable reference to the field behind the variable). The `fmi2Get*`/`fmi2Set*`
//! dispatch, the `start` values (read from `Model::new()`), modelDescription.xml and
//! documentation/index.html are all derived from this one table.
//!
//! ```text
//! let mut t = Table::new();
//! t.real(1, "u", |m: &mut M, _| &mut m.u).input().unit(&units::ONE).desc("input");
//! t.reals(10, "q", 7, |m: &mut M, i| &mut m.q[i]).output().unit(&units::RAD); // q[1]..q[7]
//! ```

use std::ops::Range;
use std::sync::Arc;

use crate::state::State;

/// `causality` (section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` (section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` (section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Causality {
    /// Every value, in declaration order.
    pub const ALL: &'static [Causality] = &[
        Causality::Parameter,
        Causality::CalculatedParameter,
        Causality::Input,
        Causality::Output,
        Causality::Local,
        Causality::Independent,
    ];

    /// The value whose XML name is `name` (the inverse of [`Causality::name`]).
    pub fn from_name(name: &str) -> Option<Causality> {
        Self::ALL.iter().copied().find(|v| v.name() == name)
    }

    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

impl Variability {
    /// Every value, in declaration order.
    pub const ALL: &'static [Variability] = &[
        Variability::Constant,
        Variability::Fixed,
        Variability::Tunable,
        Variability::Discrete,
        Variability::Continuous,
    ];

    /// The value whose XML name is `name` (the inverse of [`Variability::name`]).
    pub fn from_name(name: &str) -> Option<Variability> {
        Self::ALL.iter().copied().find(|v| v.name() == name)
    }

    pub fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl Initial {
    pub fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// A unit with its exponents of the SI base units (section 2.2.2, `UnitDefinitions`).
/// Declare each unit once, as a `const` or `static`, and reference it from the variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i32; 8],
    pub factor: f64,
    pub offset: f64,
}

impl Unit {
    /// Base-unit names in the order of [`Unit::exponents`] (the XML attribute names).
    pub const BASE: [&'static str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

    /// A unit named `name`; give its exponents with [`Unit::si`].
    pub const fn new(name: &'static str) -> Unit {
        Unit {
            name,
            exponents: [0; 8],
            factor: 1.0,
            offset: 0.0,
        }
    }

    /// `Unit::new("N").si([1, 1, -2, 0, 0, 0, 0, 0])`: exponents of kg, m, s, A, K, mol, cd, rad.
    pub const fn si(mut self, exponents: [i32; 8]) -> Unit {
        self.exponents = exponents;
        self
    }

    /// value in SI = factor * value + offset.
    pub const fn scaled(mut self, factor: f64, offset: f64) -> Unit {
        self.factor = factor;
        self.offset = offset;
        self
    }
}

/// Frequently used SI units, each declared once.
pub mod units {
    use super::Unit;
    /// Dimensionless.
    pub const ONE: Unit = Unit::new("1");
    pub const KG: Unit = Unit::new("kg").si([1, 0, 0, 0, 0, 0, 0, 0]);
    pub const M: Unit = Unit::new("m").si([0, 1, 0, 0, 0, 0, 0, 0]);
    pub const S: Unit = Unit::new("s").si([0, 0, 1, 0, 0, 0, 0, 0]);
    pub const HZ: Unit = Unit::new("Hz").si([0, 0, -1, 0, 0, 0, 0, 0]);
    pub const M_PER_S: Unit = Unit::new("m/s").si([0, 1, -1, 0, 0, 0, 0, 0]);
    pub const M_PER_S2: Unit = Unit::new("m/s2").si([0, 1, -2, 0, 0, 0, 0, 0]);
    pub const RAD: Unit = Unit::new("rad").si([0, 0, 0, 0, 0, 0, 0, 1]);
    pub const RAD_PER_S: Unit = Unit::new("rad/s").si([0, 0, -1, 0, 0, 0, 0, 1]);
    pub const RAD_PER_S2: Unit = Unit::new("rad/s2").si([0, 0, -2, 0, 0, 0, 0, 1]);
    pub const N: Unit = Unit::new("N").si([1, 1, -2, 0, 0, 0, 0, 0]);
    pub const N_M: Unit = Unit::new("N.m").si([1, 2, -2, 0, 0, 0, 0, 0]);
    pub const N_PER_M: Unit = Unit::new("N/m").si([1, 0, -2, 0, 0, 0, 0, 0]);
    pub const N_S_PER_M: Unit = Unit::new("N.s/m").si([1, 0, -1, 0, 0, 0, 0, 0]);
    pub const N_PER_S: Unit = Unit::new("N/s").si([1, 1, -3, 0, 0, 0, 0, 0]);
    pub const N_M_PER_S: Unit = Unit::new("N.m/s").si([1, 2, -3, 0, 0, 0, 0, 0]);
    pub const N_M_PER_RAD: Unit = Unit::new("N.m/rad").si([1, 2, -2, 0, 0, 0, 0, -1]);
    pub const N_M_S_PER_RAD: Unit = Unit::new("N.m.s/rad").si([1, 2, -1, 0, 0, 0, 0, -1]);
    pub const KG_M2: Unit = Unit::new("kg.m2").si([1, 2, 0, 0, 0, 0, 0, 0]);

    /// Per-element units of 6-vectors `[linear x, y, z; angular x, y, z]` (rigid-body
    /// mechanics), for [`Vars::units`](super::Vars::units).
    pub mod six_dof {
        use super::*;
        pub const POSE: [&Unit; 6] = [&M, &M, &M, &RAD, &RAD, &RAD];
        pub const TWIST: [&Unit; 6] = [
            &M_PER_S, &M_PER_S, &M_PER_S, &RAD_PER_S, &RAD_PER_S, &RAD_PER_S,
        ];
        pub const ACCEL: [&Unit; 6] = [
            &M_PER_S2,
            &M_PER_S2,
            &M_PER_S2,
            &RAD_PER_S2,
            &RAD_PER_S2,
            &RAD_PER_S2,
        ];
        pub const WRENCH: [&Unit; 6] = [&N, &N, &N, &N_M, &N_M, &N_M];
        pub const WRENCH_RATE: [&Unit; 6] = [
            &N_PER_S, &N_PER_S, &N_PER_S, &N_M_PER_S, &N_M_PER_S, &N_M_PER_S,
        ];
        pub const STIFFNESS: [&Unit; 6] = [
            &N_PER_M,
            &N_PER_M,
            &N_PER_M,
            &N_M_PER_RAD,
            &N_M_PER_RAD,
            &N_M_PER_RAD,
        ];
        pub const DAMPING: [&Unit; 6] = [
            &N_S_PER_M,
            &N_S_PER_M,
            &N_S_PER_M,
            &N_M_S_PER_RAD,
            &N_M_S_PER_RAD,
            &N_M_S_PER_RAD,
        ];
        pub const INERTIA: [&Unit; 6] = [&KG, &KG, &KG, &KG_M2, &KG_M2, &KG_M2];
    }
}

/// An enumeration type (section 2.2.3, `SimpleType` with `Enumeration`); the items have the
/// values 1, 2, ... in order. Usually declared with [`fmi_enum!`](crate::fmi_enum).
#[derive(Debug, PartialEq)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    /// `(name, description)` of the items with values 1..=N.
    pub items: &'static [(&'static str, &'static str)],
}

impl EnumType {
    /// "1{eq}first, 2{eq}second, ...": the values and items, for messages and descriptions.
    pub fn listing(&self, eq: &str) -> String {
        let items: Vec<String> = self
            .items
            .iter()
            .enumerate()
            .map(|(k, it)| format!("{}{eq}{}", k + 1, it.0))
            .collect();
        items.join(", ")
    }

    pub fn item(&self, value: i32) -> Option<&'static str> {
        usize::try_from(value)
            .ok()
            .and_then(|v| v.checked_sub(1))
            .and_then(|i| self.items.get(i))
            .map(|it| it.0)
    }
}

/// A Rust enum that is an FMI Enumeration (implemented by [`fmi_enum!`](crate::fmi_enum)).
pub trait FmiEnum: Copy + 'static {
    const TYPE: &'static EnumType;
    /// The FMI value (1-based).
    fn to_value(self) -> i32;
    fn from_value(value: i32) -> Option<Self>;
}

/// Declares a Rust enum together with its FMI enumeration type.
///
/// ```text
/// fmi2_slave::fmi_enum! {
///     /// Integration method.
///     pub enum Method = "Method": "integration method" {
///         Exact = "exact": "closed-form solution over each step",
///         Euler = "euler": "explicit Euler on the sub-steps",
///     }
/// }
/// ```
#[macro_export]
macro_rules! fmi_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident = $type_name:literal : $type_desc:literal {
            $($variant:ident = $item:literal : $item_desc:literal),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, $crate::__private::serde::Serialize, $crate::__private::serde::Deserialize)]
        #[serde(crate = "fmi2_slave::__private::serde")]
        $vis enum $name { $($variant),+ }

        impl $crate::FmiEnum for $name {
            const TYPE: &'static $crate::EnumType = &$crate::EnumType {
                name: $type_name,
                description: $type_desc,
                items: &[$(($item, $item_desc)),+],
            };
            fn to_value(self) -> i32 {
                const ALL: &[$name] = &[$($name::$variant),+];
                ALL.iter().position(|v| *v == self).map_or(0, |i| i as i32 + 1)
            }
            fn from_value(value: i32) -> Option<Self> {
                const ALL: &[$name] = &[$($name::$variant),+];
                usize::try_from(value).ok().and_then(|v| v.checked_sub(1)).and_then(|i| ALL.get(i)).copied()
            }
        }
    };
}

pub(crate) type Lens<M, T> = Arc<dyn for<'a> Fn(&'a mut M, usize) -> &'a mut T + Send + Sync>;
/// A whole Real vector of the model ([`Table::reals_slice`]): its elements are `lens(m)[i]`.
pub(crate) type SliceLens<M> = Arc<dyn for<'a> Fn(&'a mut M) -> &'a mut [f64] + Send + Sync>;
/// Reads an Integer or Enumeration value (element index as for a lens).
pub(crate) type IntGet<M> = Arc<dyn Fn(&mut M, usize) -> i32 + Send + Sync>;
/// Writes an Integer or Enumeration value the instance has checked (bounds or item).
pub(crate) type IntSet<M> = Arc<dyn Fn(&mut M, usize, i32) + Send + Sync>;

/// Element `i` of a [`Table::reals_slice`] vector (the explicit lifetime makes the closure
/// over it higher-ranked).
#[inline]
fn element(values: &mut [f64], i: usize) -> &mut f64 {
    &mut values[i]
}

/// The typed part of a variable: its FMI type, type-specific attributes and its lens.
pub enum Value<M> {
    Real {
        lens: Lens<M, f64>,
        /// The whole vector, for a variable of [`Table::reals_slice`] (the same storage as
        /// `lens`): what reads all its elements at once, such as the instance's check that
        /// the model computed finite values, makes one call instead of one per element.
        slice: Option<SliceLens<M>>,
        unit: Option<&'static Unit>,
        min: Option<f64>,
        max: Option<f64>,
    },
    /// An Integer: a model field (`Table::integer`) or the storage of an enumeration (its
    /// `_code` twin, [`crate::twins`]), hence accessors rather than a lens.
    Integer {
        get: IntGet<M>,
        set: IntSet<M>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        lens: Lens<M, bool>,
    },
    String {
        lens: Lens<M, String>,
    },
    Enumeration {
        ty: &'static EnumType,
        get: IntGet<M>,
        set: IntSet<M>,
    },
}

impl<M> Clone for Value<M> {
    fn clone(&self) -> Self {
        match self {
            Value::Real {
                lens,
                slice,
                unit,
                min,
                max,
            } => Value::Real {
                lens: lens.clone(),
                slice: slice.clone(),
                unit: *unit,
                min: *min,
                max: *max,
            },
            Value::Integer { get, set, min, max } => Value::Integer {
                get: get.clone(),
                set: set.clone(),
                min: *min,
                max: *max,
            },
            Value::Boolean { lens } => Value::Boolean { lens: lens.clone() },
            Value::String { lens } => Value::String { lens: lens.clone() },
            Value::Enumeration { ty, get, set } => Value::Enumeration {
                ty,
                get: get.clone(),
                set: set.clone(),
            },
        }
    }
}

/// The FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl Type {
    /// Every value, in declaration order.
    pub const ALL: &'static [Type] = &[
        Type::Real,
        Type::Integer,
        Type::Boolean,
        Type::String,
        Type::Enumeration,
    ];

    /// The value whose XML name is `name` (the inverse of [`Type::name`]).
    pub fn from_name(name: &str) -> Option<Type> {
        Self::ALL.iter().copied().find(|v| v.name() == name)
    }

    pub fn name(self) -> &'static str {
        match self {
            Type::Real => "Real",
            Type::Integer => "Integer",
            Type::Boolean => "Boolean",
            Type::String => "String",
            Type::Enumeration => "Enumeration",
        }
    }
}

/// One scalar variable.
pub struct Variable<M> {
    pub name: String,
    pub value_reference: u32,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: the standard's default for the causality/variability combination.
    pub initial: Option<Initial>,
    /// The element index passed to the lens (0 for scalars, i for `name[i+1]`).
    pub index: usize,
    pub value: Value<M>,
    /// An Enumeration parameter or input and its Integer `_code` twin name one storage:
    /// `Some(pair)` on both, the index of the pair in [`crate::twins`]' list.
    pub twin: Option<u32>,
    /// Computed when read ([`Vars::on_demand`]), not by the step.
    pub on_demand: bool,
}

impl<M> Clone for Variable<M> {
    fn clone(&self) -> Self {
        Variable {
            name: self.name.clone(),
            value_reference: self.value_reference,
            description: self.description.clone(),
            causality: self.causality,
            variability: self.variability,
            initial: self.initial,
            index: self.index,
            value: self.value.clone(),
            twin: self.twin,
            on_demand: self.on_demand,
        }
    }
}

impl<M> Variable<M> {
    pub fn ty(&self) -> Type {
        match self.value {
            Value::Real { .. } => Type::Real,
            Value::Integer { .. } => Type::Integer,
            Value::Boolean { .. } => Type::Boolean,
            Value::String { .. } => Type::String,
            Value::Enumeration { .. } => Type::Enumeration,
        }
    }

    /// The effective `initial` (the explicit one, or the default of table 2.2.7).
    pub fn effective_initial(&self) -> Option<Initial> {
        if self.initial.is_some() {
            return self.initial;
        }
        match (self.causality, self.variability) {
            (Causality::Input | Causality::Independent, _) => None,
            (_, Variability::Constant) => Some(Initial::Exact),
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter | Causality::Output | Causality::Local, _) => {
                Some(Initial::Calculated)
            }
        }
    }

    /// Whether the XML carries a `start` value (required for inputs and initial = exact or
    /// approx, forbidden for initial = calculated).
    pub fn has_start(&self) -> bool {
        self.causality == Causality::Input
            || matches!(
                self.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            )
    }

    /// Whether `fmi2Set*` may set this variable in `state` (section 4.2.4, footnotes of the
    /// state table): before initialization, variables with a start value; in
    /// initialization mode, inputs and initial = exact; after it, inputs and tunable
    /// parameters only.
    #[inline]
    pub fn settable_in(&self, state: State) -> Result<(), &'static str> {
        if self.variability == Variability::Constant {
            return Err("it is a constant");
        }
        let input = self.causality == Causality::Input;
        match state {
            State::Instantiated if input || self.has_start() => Ok(()),
            State::Instantiated => Err("it has no start value (initial = calculated)"),
            State::InitializationMode
                if input || self.effective_initial() == Some(Initial::Exact) =>
            {
                Ok(())
            }
            State::InitializationMode => Err(
                "only inputs and variables with initial = exact can be set in initialization mode",
            ),
            State::StepComplete
                if input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable) =>
            {
                Ok(())
            }
            State::StepComplete if self.causality == Causality::Parameter => {
                Err("it is a fixed parameter, settable only before fmi2ExitInitializationMode")
            }
            State::StepComplete => {
                Err("only inputs and tunable parameters can be set after initialization")
            }
            _ => Err("no variable can be set in this state"),
        }
    }
}

/// The variable table of a model, built with the typed adders and the [`Vars`] modifiers.
pub struct Table<M> {
    pub vars: Vec<Variable<M>>,
}

impl<M> Default for Table<M> {
    fn default() -> Self {
        Table { vars: Vec::new() }
    }
}

impl<M> Clone for Table<M> {
    fn clone(&self) -> Self {
        Table {
            vars: self.vars.clone(),
        }
    }
}

impl<M> Table<M> {
    /// The Real variables whose values the model holds, so an FMU state carries them: all
    /// but the outputs computed on demand ([`Vars::on_demand`], derived when read).
    pub fn held_reals(&self) -> impl Iterator<Item = &Variable<M>> {
        self.vars
            .iter()
            .filter(|v| v.ty() == Type::Real && !v.on_demand)
    }
}

impl<M: 'static> Table<M> {
    pub fn new() -> Self {
        Self::default()
    }

    pub(crate) fn push(
        &mut self,
        vr: u32,
        name: &str,
        n: Option<usize>,
        value: Value<M>,
    ) -> Vars<'_, M> {
        let start = self.vars.len();
        let count = n.unwrap_or(1);
        let continuous = matches!(value, Value::Real { .. });
        for i in 0..count {
            self.vars.push(Variable {
                name: match n {
                    None => name.to_string(),
                    Some(_) => format!("{name}[{}]", i + 1),
                },
                value_reference: vr + i as u32,
                description: String::new(),
                causality: Causality::Local,
                variability: if continuous {
                    Variability::Continuous
                } else {
                    Variability::Discrete
                },
                initial: None,
                index: i,
                value: value.clone(),
                twin: None,
                on_demand: false,
            });
        }
        let end = self.vars.len();
        Vars {
            table: self,
            range: start..end,
        }
    }

    /// A Real scalar; `lens` returns the model's field.
    pub fn real<F>(&mut self, vr: u32, name: &str, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut f64 + Send + Sync + 'static,
    {
        self.push(
            vr,
            name,
            None,
            Value::Real {
                lens: Arc::new(lens),
                slice: None,
                unit: None,
                min: None,
                max: None,
            },
        )
    }

    /// Real vector `name[1]..name[n]` with value references `vr..vr+n`; `lens(m, i)` returns
    /// element `i` (0-based).
    pub fn reals<F>(&mut self, vr: u32, name: &str, n: usize, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut f64 + Send + Sync + 'static,
    {
        self.push(
            vr,
            name,
            Some(n),
            Value::Real {
                lens: Arc::new(lens),
                slice: None,
                unit: None,
                min: None,
                max: None,
            },
        )
    }

    /// Real vector `name[1]..name[n]` with value references `vr..vr+n` over one slice of the
    /// model: `lens(m)` returns the whole vector (at least `n` elements, which the table's
    /// validation checks), element `i` (0-based) is `lens(m)[i]`. The same variables as
    /// [`Table::reals`]; reading all of them (the instance's finite check after every step)
    /// takes one call instead of `n`.
    pub fn reals_slice<F>(&mut self, vr: u32, name: &str, n: usize, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M) -> &'a mut [f64] + Send + Sync + 'static,
    {
        let slice = Arc::new(lens);
        let whole = slice.clone();
        self.push(
            vr,
            name,
            Some(n),
            Value::Real {
                lens: Arc::new(move |m: &mut M, i: usize| element(whole(m), i)),
                slice: Some(slice),
                unit: None,
                min: None,
                max: None,
            },
        )
    }

    fn integer_value<F>(lens: F) -> Value<M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut i32 + Send + Sync + 'static,
    {
        let lens = Arc::new(lens);
        let get_lens = lens.clone();
        Value::Integer {
            get: Arc::new(move |m, i| *get_lens(m, i)),
            set: Arc::new(move |m, i, v| *lens(m, i) = v),
            min: None,
            max: None,
        }
    }

    pub fn integer<F>(&mut self, vr: u32, name: &str, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut i32 + Send + Sync + 'static,
    {
        self.push(vr, name, None, Self::integer_value(lens))
    }

    pub fn integers<F>(&mut self, vr: u32, name: &str, n: usize, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut i32 + Send + Sync + 'static,
    {
        self.push(vr, name, Some(n), Self::integer_value(lens))
    }

    pub fn boolean<F>(&mut self, vr: u32, name: &str, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut bool + Send + Sync + 'static,
    {
        self.push(
            vr,
            name,
            None,
            Value::Boolean {
                lens: Arc::new(lens),
            },
        )
    }

    pub fn booleans<F>(&mut self, vr: u32, name: &str, n: usize, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut bool + Send + Sync + 'static,
    {
        self.push(
            vr,
            name,
            Some(n),
            Value::Boolean {
                lens: Arc::new(lens),
            },
        )
    }

    pub fn string<F>(&mut self, vr: u32, name: &str, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut String + Send + Sync + 'static,
    {
        self.push(
            vr,
            name,
            None,
            Value::String {
                lens: Arc::new(lens),
            },
        )
    }

    fn enum_value<E: FmiEnum, F>(lens: F) -> Value<M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut E + Send + Sync + 'static,
    {
        let lens = Arc::new(lens);
        let get_lens = lens.clone();
        Value::Enumeration {
            ty: E::TYPE,
            get: Arc::new(move |m, i| get_lens(m, i).to_value()),
            set: Arc::new(move |m, i, v| {
                if let Some(e) = E::from_value(v) {
                    *lens(m, i) = e;
                }
            }),
        }
    }

    /// An Enumeration scalar backed by a Rust enum declared with [`fmi_enum!`](crate::fmi_enum).
    pub fn enumeration<E: FmiEnum, F>(&mut self, vr: u32, name: &str, lens: F) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut E + Send + Sync + 'static,
    {
        self.push(vr, name, None, Self::enum_value(lens))
    }

    pub fn enumerations<E: FmiEnum, F>(
        &mut self,
        vr: u32,
        name: &str,
        n: usize,
        lens: F,
    ) -> Vars<'_, M>
    where
        F: for<'a> Fn(&'a mut M, usize) -> &'a mut E + Send + Sync + 'static,
    {
        self.push(vr, name, Some(n), Self::enum_value(lens))
    }

    /// The variable with value reference `vr` (value references are unique over all types).
    pub fn find(&self, vr: u32) -> Option<&Variable<M>> {
        self.vars.iter().find(|v| v.value_reference == vr)
    }
}

/// The variables added by one adder call (one scalar or all elements of a vector); every
/// modifier applies to all of them.
pub struct Vars<'a, M> {
    table: &'a mut Table<M>,
    range: Range<usize>,
}

impl<M> Vars<'_, M> {
    fn each(self, f: impl Fn(&mut Variable<M>)) -> Self {
        for v in &mut self.table.vars[self.range.clone()] {
            f(v);
        }
        self
    }

    fn causality(self, c: Causality, variability: Option<Variability>) -> Self {
        self.each(|v| {
            v.causality = c;
            if let Some(var) = variability {
                v.variability = var;
            }
        })
    }

    /// `causality="input"` (continuous for Real, discrete otherwise).
    pub fn input(self) -> Self {
        self.causality(Causality::Input, None)
    }
    /// `causality="output"` (continuous for Real, discrete otherwise).
    pub fn output(self) -> Self {
        self.causality(Causality::Output, None)
    }
    /// An output the model computes when it is read, not at every step (an expensive one
    /// that masters often leave unread): its lens computes it from the model's state. The
    /// layer's finiteness checks after a step, after initialization and of a restored FMU
    /// state skip it; `fmi2GetReal` still returns no non-finite value of it.
    pub fn on_demand(self) -> Self {
        self.each(|v| v.on_demand = true)
    }
    /// `causality="local"`.
    pub fn local(self) -> Self {
        self.causality(Causality::Local, None)
    }
    /// A fixed parameter: settable only before `fmi2ExitInitializationMode`.
    pub fn parameter(self) -> Self {
        self.causality(Causality::Parameter, Some(Variability::Fixed))
    }
    /// A tunable parameter: settable between steps too.
    pub fn tunable(self) -> Self {
        self.causality(Causality::Parameter, Some(Variability::Tunable))
    }
    /// `causality="calculatedParameter"`, fixed.
    pub fn calculated_parameter(self) -> Self {
        self.causality(Causality::CalculatedParameter, Some(Variability::Fixed))
    }
    pub fn variability(self, variability: Variability) -> Self {
        self.each(|v| v.variability = variability)
    }
    pub fn initial(self, initial: Initial) -> Self {
        self.each(|v| v.initial = Some(initial))
    }
    pub fn desc(self, description: &str) -> Self {
        self.each(|v| v.description = description.to_string())
    }
    /// The unit of a Real variable (ignored for other types).
    pub fn unit(self, unit: &'static Unit) -> Self {
        self.each(|v| {
            if let Value::Real { unit: u, .. } = &mut v.value {
                *u = Some(unit);
            }
        })
    }
    /// Inclusive lower bound (Real and Integer).
    pub fn min(self, min: f64) -> Self {
        self.each(|v| match &mut v.value {
            Value::Real { min: m, .. } => *m = Some(min),
            Value::Integer { min: m, .. } => *m = Some(min as i32),
            _ => {}
        })
    }
    /// Inclusive upper bound (Real and Integer).
    pub fn max(self, max: f64) -> Self {
        self.each(|v| match &mut v.value {
            Value::Real { max: m, .. } => *m = Some(max),
            Value::Integer { max: m, .. } => *m = Some(max as i32),
            _ => {}
        })
    }
    /// Both bounds.
    pub fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }
    /// One unit per element of a Real vector, e.g. `[N, N, N, N.m, N.m, N.m]` for a wrench
    /// (elements beyond the slice keep theirs; ignored for other types).
    pub fn units(self, units: &[&'static Unit]) -> Self {
        for v in &mut self.table.vars[self.range.clone()] {
            if let (Value::Real { unit, .. }, Some(u)) = (&mut v.value, units.get(v.index)) {
                *unit = Some(*u);
            }
        }
        self
    }
}
