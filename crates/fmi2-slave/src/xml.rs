//! modelDescription.xml (FMI 2.0.4 chapter 2.2 and section 4.3), written from the variable
//! table, with a GUID derived from the rest of the document.

use std::collections::BTreeMap;
use std::fmt::Write;

use crate::logging::CATEGORIES;
use crate::model::Model;
use crate::variables::{
    Causality, EnumType, Initial, Table, Type, Unit, Value, Variability, Variable,
};

/// 128-bit FNV-1a (Fowler/Noll/Vo), a small well-known non-cryptographic hash.
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013b;
    bytes
        .iter()
        .fold(OFFSET, |h, b| (h ^ u128::from(*b)).wrapping_mul(PRIME))
}

/// The hash as a UUID (version 8, "custom", RFC 9562) in braces.
pub(crate) fn uuid(hash: u128) -> String {
    let h = (hash & !(0xf << 76) & !(0x3 << 62)) | (0x8 << 76) | (0x2 << 62);
    let x = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..]
    )
}

/// XML attribute escaping.
pub fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\n' => o.push_str("&#10;"),
            '\t' => o.push_str("&#9;"),
            c if (c as u32) < 0x20 => {}
            c => o.push(c),
        }
    }
    o
}

/// An `xs:double` that parses back to the same f64.
pub fn real(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "INF".into() } else { "-INF".into() }
    } else {
        format!("{x:?}")
    }
}

/// The units and enumeration types the table uses, each once, in first-use order.
pub(crate) fn units_and_types<M>(table: &Table<M>) -> (Vec<&'static Unit>, Vec<&'static EnumType>) {
    let mut units: Vec<&'static Unit> = Vec::new();
    let mut types: Vec<&'static EnumType> = Vec::new();
    for v in &table.vars {
        match &v.value {
            Value::Real { unit: Some(u), .. } if !units.iter().any(|x| x.name == u.name) => {
                units.push(u)
            }
            Value::Enumeration { ty, .. } if !types.iter().any(|x| x.name == ty.name) => {
                types.push(ty)
            }
            _ => {}
        }
    }
    (units, types)
}

/// The start value of `v` in the default model, as XML text.
pub(crate) fn start_of<M>(v: &Variable<M>, model: &mut M) -> String {
    match &v.value {
        Value::Real { lens, .. } => real(*lens(model, v.index)),
        Value::Integer { get, .. } => get(model, v.index).to_string(),
        Value::Boolean { lens } => (if *lens(model, v.index) {
            "true"
        } else {
            "false"
        })
        .into(),
        Value::String { lens } => lens(model, v.index).clone(),
        Value::Enumeration { get, .. } => get(model, v.index).to_string(),
    }
}

/// Checks the table against the rules of section 2.2.7 and the layer's own limits.
pub fn validate<M: Model>(table: &Table<M>) -> Result<(), String> {
    let mut names = BTreeMap::new();
    let mut vrs = BTreeMap::new();
    let mut model = M::new();
    for v in &table.vars {
        let at = format!(
            "variable `{}` (value reference {})",
            v.name, v.value_reference
        );
        if v.name.is_empty() || v.name.chars().any(|c| c.is_control()) {
            return Err(format!("{at}: invalid name"));
        }
        if let Some(other) = names.insert(v.name.as_str(), v.value_reference) {
            return Err(format!(
                "{at}: name already used by value reference {other}"
            ));
        }
        if let Some(other) = vrs.insert(v.value_reference, v.name.as_str()) {
            return Err(format!("{at}: value reference already used by `{other}`"));
        }
        if v.value_reference >= crate::instance::MAX_VALUE_REFERENCE {
            return Err(format!(
                "{at}: value references must be below {}",
                crate::instance::MAX_VALUE_REFERENCE
            ));
        }
        let ty = v.ty();
        if v.variability == Variability::Continuous && ty != Type::Real {
            return Err(format!("{at}: only Real variables can be continuous"));
        }
        use Causality::*;
        use Variability::*;
        let ok = match v.causality {
            Parameter | CalculatedParameter => matches!(v.variability, Fixed | Tunable),
            Input | Output => {
                matches!(v.variability, Discrete | Continuous)
                    || (v.causality == Output && v.variability == Constant)
            }
            Local => true,
            Independent => v.variability == Continuous && ty == Type::Real,
        };
        if !ok {
            return Err(format!(
                "{at}: causality {} with variability {} is not allowed",
                v.causality.name(),
                v.variability.name()
            ));
        }
        if let Some(i) = v.initial {
            let ok = match v.causality {
                Parameter => i == Initial::Exact,
                CalculatedParameter => i != Initial::Exact,
                Input | Independent => false,
                Output | Local => v.variability != Constant || i == Initial::Exact,
            };
            if !ok {
                return Err(format!(
                    "{at}: initial = {} is not allowed for causality {}",
                    i.name(),
                    v.causality.name()
                ));
            }
        }
        if let Value::Real {
            slice: Some(slice), ..
        } = &v.value
        {
            let len = slice(&mut model).len();
            if len <= v.index {
                return Err(format!(
                    "{at}: element {} of a vector of {len} (the slice its lens returns)",
                    v.index + 1
                ));
            }
        }
        if v.has_start() {
            match &v.value {
                Value::Real { lens, min, max, .. } => {
                    let x = *lens(&mut model, v.index);
                    if !x.is_finite() {
                        return Err(format!("{at}: start value {x} is not finite"));
                    }
                    if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
                        return Err(format!(
                            "{at}: start value {x} is outside [{min:?}, {max:?}]"
                        ));
                    }
                }
                Value::Integer { get, min, max, .. } => {
                    let x = get(&mut model, v.index);
                    if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
                        return Err(format!(
                            "{at}: start value {x} is outside [{min:?}, {max:?}]"
                        ));
                    }
                }
                Value::Enumeration { ty, get, .. } => {
                    let x = get(&mut model, v.index);
                    if ty.item(x).is_none() {
                        return Err(format!(
                            "{at}: start value {x} is not an item of {}",
                            ty.name
                        ));
                    }
                }
                _ => {}
            }
        }
        if let Value::Enumeration { ty, .. } = &v.value
            && ty.items.is_empty()
        {
            return Err(format!("{at}: enumeration {} has no items", ty.name));
        }
    }
    let mut seen_units: BTreeMap<&str, &Unit> = BTreeMap::new();
    let mut seen_types: BTreeMap<&str, &EnumType> = BTreeMap::new();
    for v in &table.vars {
        let clash = match &v.value {
            Value::Real { unit: Some(u), .. } => seen_units
                .insert(u.name, u)
                .is_some_and(|prev| prev != *u)
                .then(|| format!("unit `{}`", u.name)),
            Value::Enumeration { ty, .. } => seen_types
                .insert(ty.name, ty)
                .is_some_and(|prev| prev != *ty)
                .then(|| format!("enumeration type `{}`", ty.name)),
            _ => None,
        };
        if let Some(what) = clash {
            return Err(format!(
                "{what} is declared twice with different definitions"
            ));
        }
    }
    Ok(())
}

/// `<UnitDefinitions>` of `units` (the same element in FMI 2.0 and 3.0).
pub(crate) fn unit_definitions(x: &mut String, units: &[&'static Unit]) {
    if !units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in units {
            let _ = write!(x, "    <Unit name=\"{}\">\n      <BaseUnit", esc(u.name));
            for (name, e) in Unit::BASE.iter().zip(u.exponents) {
                if e != 0 {
                    let _ = write!(x, " {name}=\"{e}\"");
                }
            }
            if u.factor != 1.0 {
                let _ = write!(x, " factor=\"{}\"", real(u.factor));
            }
            if u.offset != 0.0 {
                let _ = write!(x, " offset=\"{}\"", real(u.offset));
            }
            x.push_str("/>\n    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n\n");
    }
}

/// `<LogCategories>` of [`CATEGORIES`] (the same element in FMI 2.0 and 3.0).
pub(crate) fn log_categories(x: &mut String) {
    x.push_str("  <LogCategories>\n");
    for (name, desc) in CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            esc(desc)
        );
    }
    x.push_str("  </LogCategories>\n\n");
}

/// `<TypeDefinitions>` of the enumeration types: `element` is `SimpleType` (2.0, with the
/// `Enumeration` child `inner`) or `EnumerationType` (3.0, no child).
pub(crate) fn type_definitions(
    x: &mut String,
    types: &[&'static EnumType],
    element: &str,
    inner: Option<&str>,
) {
    if types.is_empty() {
        return;
    }
    let indent = if inner.is_some() {
        "        "
    } else {
        "      "
    };
    x.push_str("  <TypeDefinitions>\n");
    for t in types {
        let _ = writeln!(
            x,
            "    <{element} name=\"{}\" description=\"{}\">",
            esc(t.name),
            esc(t.description)
        );
        if let Some(inner) = inner {
            let _ = writeln!(x, "      <{inner}>");
        }
        for (i, (name, desc)) in t.items.iter().enumerate() {
            let _ = writeln!(
                x,
                "{indent}<Item name=\"{}\" value=\"{}\" description=\"{}\"/>",
                esc(name),
                i + 1,
                esc(desc)
            );
        }
        if let Some(inner) = inner {
            let _ = writeln!(x, "      </{inner}>");
        }
        let _ = writeln!(x, "    </{element}>");
    }
    x.push_str("  </TypeDefinitions>\n\n");
}

/// `<DefaultExperiment>` of `M` (the same element in 2.0 and 3.0), if it has an attribute.
pub(crate) fn default_experiment<M: Model>(x: &mut String) {
    let de = M::DEFAULT_EXPERIMENT;
    let attrs: Vec<String> = [
        ("startTime", de.start_time),
        ("stopTime", de.stop_time),
        ("tolerance", de.tolerance),
        ("stepSize", de.step_size),
    ]
    .iter()
    .filter_map(|(n, v)| v.map(|v| format!("{n}=\"{}\"", real(v))))
    .collect();
    if !attrs.is_empty() {
        let _ = write!(x, "  <DefaultExperiment {}/>\n\n", attrs.join(" "));
    }
}

/// The type-specific attributes of a variable (`declaredType`, `unit`, `min`, `max`; the
/// same names in 2.0 and 3.0); `with_unit` false leaves the unit out.
pub(crate) fn type_attributes<M>(x: &mut String, value: &Value<M>, with_unit: bool) {
    match value {
        Value::Enumeration { ty, .. } => {
            let _ = write!(x, " declaredType=\"{}\"", esc(ty.name));
        }
        Value::Real { unit, min, max, .. } => {
            if let (Some(u), true) = (unit, with_unit) {
                let _ = write!(x, " unit=\"{}\"", esc(u.name));
            }
            if let Some(m) = min.filter(|m| m.is_finite()) {
                let _ = write!(x, " min=\"{}\"", real(m));
            }
            if let Some(m) = max.filter(|m| m.is_finite()) {
                let _ = write!(x, " max=\"{}\"", real(m));
            }
        }
        Value::Integer { min, max, .. } => {
            if let Some(m) = min {
                let _ = write!(x, " min=\"{m}\"");
            }
            if let Some(m) = max {
                let _ = write!(x, " max=\"{m}\"");
            }
        }
        _ => {}
    }
}

pub(crate) const GUID_PLACEHOLDER: &str = "@GUID@";

fn write_xml<M: Model>(table: &Table<M>, guid: &str) -> String {
    let mut x = String::with_capacity(256 * table.vars.len() + 4096);
    let b = |v: bool| if v { "true" } else { "false" };
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{}\"\n  guid=\"{}\"\n  description=\"{}\"\n",
        esc(M::MODEL_NAME),
        guid,
        esc(M::DESCRIPTION)
    );
    if !M::AUTHOR.is_empty() {
        let _ = writeln!(x, "  author=\"{}\"", esc(M::AUTHOR));
    }
    if !M::VERSION.is_empty() {
        let _ = writeln!(x, "  version=\"{}\"", esc(M::VERSION));
    }
    let _ = write!(
        x,
        "  generationTool=\"fmi2-slave {}\"\n  variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"0\">\n\n",
        env!("CARGO_PKG_VERSION")
    );
    let _ = write!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"{}\"\n    canInterpolateInputs=\"false\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    \
         canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    \
         providesDirectionalDerivative=\"false\"/>\n\n",
        esc(M::MODEL_IDENTIFIER),
        b(M::CAN_HANDLE_VARIABLE_COMMUNICATION_STEP_SIZE)
    );
    let (units, types) = units_and_types(table);
    unit_definitions(&mut x, &units);
    type_definitions(&mut x, &types, "SimpleType", Some("Enumeration"));
    log_categories(&mut x);
    default_experiment::<M>(&mut x);

    let mut model = M::new();
    x.push_str("  <ModelVariables>\n");
    for (i, v) in table.vars.iter().enumerate() {
        let _ = write!(
            x,
            "    <!-- {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{}\"",
            i + 1,
            esc(&v.name),
            v.value_reference
        );
        if !v.description.is_empty() {
            let _ = write!(x, " description=\"{}\"", esc(&v.description));
        }
        let _ = write!(
            x,
            " causality=\"{}\" variability=\"{}\"",
            v.causality.name(),
            v.variability.name()
        );
        if let Some(init) = v.initial {
            let _ = write!(x, " initial=\"{}\"", init.name());
        }
        x.push_str(">\n      <");
        x.push_str(v.ty().name());
        type_attributes(&mut x, &v.value, true);
        if v.has_start() {
            let _ = write!(x, " start=\"{}\"", esc(&start_of(v, &mut model)));
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n\n  <ModelStructure>\n");
    let outputs: Vec<usize> = (0..table.vars.len())
        .filter(|&i| table.vars[i].causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        let deps = if M::DIRECT_FEEDTHROUGH {
            ""
        } else {
            " dependencies=\"\""
        };
        for i in &outputs {
            let _ = writeln!(x, "      <Unknown index=\"{}\"{deps}/>", i + 1);
        }
        x.push_str("    </Outputs>\n");
    }
    // Section 2.2.8: outputs and calculated parameters with initial = approx or calculated.
    // Without a dependencies attribute an initial unknown depends on all knowns.
    let initial_unknowns: Vec<usize> = (0..table.vars.len())
        .filter(|&i| {
            let v = &table.vars[i];
            matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            ) && matches!(
                v.effective_initial(),
                Some(Initial::Approx | Initial::Calculated)
            )
        })
        .collect();
    if !initial_unknowns.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for i in &initial_unknowns {
            let _ = writeln!(x, "      <Unknown index=\"{}\"/>", i + 1);
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n\n</fmiModelDescription>\n");
    x
}

/// The GUID of the FMU: a hash of its model description without the GUID, so any change of
/// the interface (or of the layer version) changes it.
pub fn guid_of<M: Model>(table: &Table<M>) -> String {
    uuid(fnv1a_128(
        write_xml::<M>(table, GUID_PLACEHOLDER).as_bytes(),
    ))
}

/// modelDescription.xml of `M` (validates the table first).
pub fn model_description<M: Model>() -> Result<String, String> {
    let table = crate::twins::table::<M>();
    validate::<M>(&table)?;
    Ok(write_xml::<M>(&table, &guid_of::<M>(&table)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Experiment, ModelError, StepError};

    #[derive(Clone, serde::Serialize, serde::Deserialize)]
    struct Tiny {
        a: f64,
        n: i32,
        mode: Mode,
    }

    #[derive(Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
    enum Mode {
        A,
        B,
    }

    crate::fmi_enum_codec! {
        ModeItems for Mode = "Mode": "a test mode" {
            A = "a": "first",
            B = "b": "second",
        }
    }

    /// A model whose table is given by the test.
    macro_rules! model_with {
        ($name:ident, $table:expr) => {
            #[derive(Clone, serde::Serialize, serde::Deserialize)]
            struct $name(Tiny);
            impl Model for $name {
                const MODEL_NAME: &'static str = "T";
                const MODEL_IDENTIFIER: &'static str = "T";
                const DESCRIPTION: &'static str = "";
                fn variables() -> Table<Self> {
                    let f: fn() -> Table<Self> = $table;
                    f()
                }
                fn new() -> Self {
                    $name(Tiny {
                        a: 1.0,
                        n: 0,
                        mode: Mode::A,
                    })
                }
                fn exit_initialization(&mut self, _: &Experiment) -> Result<(), ModelError> {
                    Ok(())
                }
                fn do_step(&mut self, _: &crate::Step) -> Result<(), StepError> {
                    Ok(())
                }
            }
        };
    }

    model_with!(DupVr, || {
        let mut t = Table::new();
        t.real(1, "a", |m: &mut DupVr, _| &mut m.0.a).input();
        t.integer(1, "n", |m: &mut DupVr, _| &mut m.0.n).output();
        t
    });
    model_with!(DupName, || {
        let mut t = Table::new();
        t.real(1, "a", |m: &mut DupName, _| &mut m.0.a).input();
        t.real(2, "a", |m: &mut DupName, _| &mut m.0.a).output();
        t
    });
    model_with!(ContinuousInt, || {
        let mut t = Table::new();
        t.integer(1, "n", |m: &mut ContinuousInt, _| &mut m.0.n)
            .output()
            .variability(Variability::Continuous);
        t
    });
    model_with!(StartOutOfRange, || {
        let mut t = Table::new();
        t.real(1, "a", |m: &mut StartOutOfRange, _| &mut m.0.a)
            .parameter()
            .max(0.5);
        t
    });
    model_with!(ParameterApprox, || {
        let mut t = Table::new();
        t.real(1, "a", |m: &mut ParameterApprox, _| &mut m.0.a)
            .parameter()
            .initial(Initial::Approx);
        t
    });

    // The twin `mode_code` of the enumeration at 1 would take 10001 (twins::CODE_VR_OFFSET).
    model_with!(TwinClash, || {
        let mut t = Table::new();
        t.enumeration_via::<ModeItems, _>(1, "mode", |m: &mut TwinClash, _| &mut m.0.mode)
            .parameter();
        t.real(10_001, "a", |m: &mut TwinClash, _| &mut m.0.a)
            .input();
        t
    });

    #[test]
    fn invalid_tables_are_rejected_with_the_variable_named() {
        assert_eq!(
            model_description::<TwinClash>().unwrap_err(),
            "variable `mode_code` (value reference 10001): value reference already used by `a`"
        );
        let e = |r: Result<String, String>| r.unwrap_err();
        assert!(e(model_description::<DupVr>()).contains("value reference already used by `a`"));
        assert!(e(model_description::<DupName>()).contains("name already used"));
        assert!(
            e(model_description::<ContinuousInt>())
                .contains("only Real variables can be continuous")
        );
        assert!(e(model_description::<StartOutOfRange>()).contains("start value 1 is outside"));
        assert!(
            e(model_description::<ParameterApprox>()).contains("initial = approx is not allowed")
        );
    }

    #[test]
    fn reals_round_trip_and_special_values() {
        for x in [
            0.1,
            1.0,
            -2.5e-300,
            1e21,
            f64::MAX,
            f64::MIN_POSITIVE,
            1.0 / 3.0,
        ] {
            assert_eq!(real(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(real(f64::INFINITY), "INF");
        assert_eq!(real(f64::NEG_INFINITY), "-INF");
        assert_eq!(real(f64::NAN), "NaN");
    }

    #[test]
    fn escaping() {
        assert_eq!(
            esc("a<b & \"c\" 'd'>\n"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;&#10;"
        );
    }

    #[test]
    fn guid_is_a_version_8_uuid() {
        let g = uuid(fnv1a_128(b"x"));
        assert_eq!(g.len(), 38);
        assert_eq!(&g[15..16], "8");
        assert!(matches!(&g[20..21], "8" | "9" | "a" | "b"));
        assert_ne!(uuid(fnv1a_128(b"x")), uuid(fnv1a_128(b"y")));
        // FNV-1a 128 of the empty input is its offset basis.
        assert_eq!(fnv1a_128(b""), 0x6c62272e07bb014262b821756295c58d);
    }
}
