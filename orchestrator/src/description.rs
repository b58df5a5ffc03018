//! The parts of modelDescription.xml (FMI 2.0.4 section 2.2) the master needs, read with
//! roxmltree: the `fmi` crate's schema does not carry units of Real variables nor the items of
//! enumeration types, which validation needs.

use std::collections::HashMap;

use anyhow::{Context, Result, bail};

/// The attribute enums of a ScalarVariable and the typed value of its `start`, one definition
/// shared with the exporter.
pub use fmi2_slave::{Causality, Scalar, Type as VarType, Variability};

/// An enumeration type: items (name, value).
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    pub name: String,
    pub items: Vec<(String, i32)>,
}

impl EnumType {
    pub fn value_of(&self, item: &str) -> Option<i32> {
        self.items.iter().find(|(n, _)| n == item).map(|(_, v)| *v)
    }
    pub fn item_of(&self, value: i32) -> Option<&str> {
        self.items
            .iter()
            .find(|(_, v)| *v == value)
            .map(|(n, _)| n.as_str())
    }
    pub fn item_list(&self) -> String {
        self.items
            .iter()
            .map(|(n, v)| format!("{n} ({v})"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// One `ScalarVariable`.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<String>,
    pub unit: Option<String>,
    pub declared_type: Option<String>,
    pub start: Option<Scalar>,
    pub description: String,
}

/// A unit of `UnitDefinitions`: exponents of kg, m, s, A, K, mol, cd, rad, factor, offset.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDef {
    pub exponents: [i32; 8],
    pub factor: f64,
    pub offset: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub tolerance: Option<f64>,
    pub step: Option<f64>,
}

/// The model description of a Co-Simulation FMU.
#[derive(Clone, Debug)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: String,
    pub generation_tool: String,
    pub model_identifier: String,
    pub can_handle_variable_step: bool,
    pub can_get_and_set_state: bool,
    pub can_serialize_state: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub needs_execution_tool: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub default_experiment: DefaultExperiment,
    pub variables: Vec<Variable>,
    pub units: HashMap<String, UnitDef>,
    pub enums: HashMap<String, EnumType>,
    /// FMI 3.0 only: where each presented scalar lives in the FMU's (array) variables.
    pub fmi3: Option<Layout3>,
    pub(crate) by_name: HashMap<String, usize>,
}

/// The attribute names in which FMI 2.0 and 3.0 spell the same thing differently.
pub(crate) struct Spelling {
    /// The root's attribute that the FMU's instantiation checks against (2.0 guid, 3.0
    /// instantiationToken).
    pub token: &'static str,
    pub get_and_set_state: &'static str,
    pub serialize_state: &'static str,
    /// 3.0 has no canInterpolateInputs.
    pub interpolate_inputs: Option<&'static str>,
}

pub(crate) const FMI2: Spelling = Spelling {
    token: "guid",
    get_and_set_state: "canGetAndSetFMUstate",
    serialize_state: "canSerializeFMUstate",
    interpolate_inputs: Some("canInterpolateInputs"),
};

pub(crate) const FMI3: Spelling = Spelling {
    token: "instantiationToken",
    get_and_set_state: "canGetAndSetFMUState",
    serialize_state: "canSerializeFMUState",
    interpolate_inputs: None,
};

/// What each version's reader parses its own way.
pub(crate) struct Parts {
    pub model_identifier: String,
    pub default_experiment: DefaultExperiment,
    pub variables: Vec<Variable>,
    pub units: HashMap<String, UnitDef>,
    pub enums: HashMap<String, EnumType>,
    pub fmi3: Option<Layout3>,
}

/// The FMI 3.0 types this master imports, and the trait channel each goes through:
/// Float64 -> Real, Int32/Int64 -> Integer (Int64 range-checked), Boolean -> Boolean,
/// Enumeration (an Int64 in 3.0) -> Integer, String -> String (set only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    Int64,
    Boolean,
    Enumeration,
    String,
}

impl Type3 {
    pub fn from_name(tag: &str) -> Option<Type3> {
        Some(match tag {
            "Float64" => Type3::Float64,
            "Int32" => Type3::Int32,
            "Int64" => Type3::Int64,
            "Boolean" => Type3::Boolean,
            "Enumeration" => Type3::Enumeration,
            "String" => Type3::String,
            _ => return None,
        })
    }
    pub fn name(self) -> &'static str {
        match self {
            Type3::Float64 => "Float64",
            Type3::Int32 => "Int32",
            Type3::Int64 => "Int64",
            Type3::Boolean => "Boolean",
            Type3::Enumeration => "Enumeration",
            Type3::String => "String",
        }
    }
    /// The channel of the master (`Slave` trait) a value of this type goes through.
    pub fn channel(self) -> VarType {
        match self {
            Type3::Float64 => VarType::Real,
            Type3::Int32 | Type3::Int64 => VarType::Integer,
            Type3::Boolean => VarType::Boolean,
            Type3::Enumeration => VarType::Enumeration,
            Type3::String => VarType::String,
        }
    }
}

/// One FMI 3.0 variable (scalar or one-dimensional array; FMI 3.0 section 2.4.7.8).
#[derive(Clone, Debug, PartialEq)]
pub struct Array3 {
    pub name: String,
    /// The FMU's value reference of the whole variable.
    pub vr: u32,
    pub ty: Type3,
    /// `None`: a scalar; `Some(n)`: an array of `<Dimension>` n.
    pub dimension: Option<usize>,
    /// Index in [`ModelDescription::variables`] of the first element.
    pub first: usize,
}

impl Array3 {
    pub fn elements(&self) -> usize {
        self.dimension.unwrap_or(1)
    }
}

/// How an FMI 3.0 description maps onto the scalar variables the master sees: the
/// [`Variable::vr`] of a presented scalar is its index `k` in [`ModelDescription::variables`],
/// and `element[k]` = (index into `arrays`, element index 0..len).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Layout3 {
    pub arrays: Vec<Array3>,
    pub element: Vec<(usize, usize)>,
}

pub(crate) fn attr_bool(node: roxmltree::Node, name: &str) -> bool {
    matches!(node.attribute(name), Some("true" | "1"))
}

pub(crate) fn attr_f64(node: roxmltree::Node, name: &str, what: &str) -> Result<Option<f64>> {
    node.attribute(name)
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .with_context(|| format!("{what}: attribute {name}=\"{s}\" is not a number"))
        })
        .transpose()
}

/// `DefaultExperiment` (FMI 2.0.4 section 2.2.5, 3.0 section 2.4.9).
pub(crate) fn parse_default_experiment(de: Option<roxmltree::Node>) -> Result<DefaultExperiment> {
    let Some(de) = de else {
        return Ok(DefaultExperiment::default());
    };
    Ok(DefaultExperiment {
        start: attr_f64(de, "startTime", "DefaultExperiment")?,
        stop: attr_f64(de, "stopTime", "DefaultExperiment")?,
        tolerance: attr_f64(de, "tolerance", "DefaultExperiment")?,
        step: attr_f64(de, "stepSize", "DefaultExperiment")?,
    })
}

/// `UnitDefinitions` (the same in FMI 2.0.4 section 2.2.2 and 3.0 section 2.4.3).
pub(crate) fn parse_units(ud: Option<roxmltree::Node>) -> Result<HashMap<String, UnitDef>> {
    let mut units = HashMap::new();
    if let Some(ud) = ud {
        for u in ud.children().filter(|n| n.has_tag_name("Unit")) {
            let name = u.attribute("name").unwrap_or("").to_string();
            let mut def = UnitDef {
                exponents: [0; 8],
                factor: 1.0,
                offset: 0.0,
            };
            if let Some(b) = u.children().find(|n| n.has_tag_name("BaseUnit")) {
                for (k, base) in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]
                    .iter()
                    .enumerate()
                {
                    if let Some(v) = b.attribute(*base) {
                        def.exponents[k] = v
                            .trim()
                            .parse()
                            .with_context(|| format!("unit {name}: {base}=\"{v}\""))?;
                    }
                }
                def.factor = attr_f64(b, "factor", "BaseUnit")?.unwrap_or(1.0);
                def.offset = attr_f64(b, "offset", "BaseUnit")?.unwrap_or(0.0);
            }
            units.insert(name, def);
        }
    }
    Ok(units)
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<ModelDescription> {
        let doc = roxmltree::Document::parse(xml)
            .context("modelDescription.xml is not well-formed XML")?;
        let root = doc.root_element();
        if root.tag_name().name() != "fmiModelDescription" {
            bail!(
                "modelDescription.xml: the root element is <{}>, not <fmiModelDescription>",
                root.tag_name().name()
            );
        }
        let fmi_version = root.attribute("fmiVersion").unwrap_or("").to_string();
        if fmi_version != "2.0" {
            bail!(
                "modelDescription.xml: fmiVersion=\"{fmi_version}\"; this parser reads FMI 2.0 (3.0: description3.rs)"
            );
        }
        let child = |name: &str| root.children().find(|n| n.has_tag_name(name));
        let cs = child("CoSimulation")
            .context("modelDescription.xml: no <CoSimulation> element (this master runs Co-Simulation FMUs only)")?;
        let model_identifier = cs
            .attribute("modelIdentifier")
            .context("<CoSimulation> has no modelIdentifier")?
            .to_string();

        let default_experiment = parse_default_experiment(child("DefaultExperiment"))?;

        let units = parse_units(child("UnitDefinitions"))?;

        // SimpleTypes: enumeration items, and the unit a Real type gives its variables.
        let mut enums = HashMap::new();
        let mut type_units: HashMap<String, String> = HashMap::new();
        if let Some(td) = child("TypeDefinitions") {
            for st in td.children().filter(|n| n.has_tag_name("SimpleType")) {
                let name = st.attribute("name").unwrap_or("").to_string();
                if let Some(e) = st.children().find(|n| n.has_tag_name("Enumeration")) {
                    let mut items = Vec::new();
                    for it in e.children().filter(|n| n.has_tag_name("Item")) {
                        let item = it.attribute("name").unwrap_or("").to_string();
                        let value = it
                            .attribute("value")
                            .and_then(|v| v.trim().parse::<i32>().ok())
                            .with_context(|| {
                                format!("enumeration {name}: item {item} has no integer value")
                            })?;
                        items.push((item, value));
                    }
                    enums.insert(name.clone(), EnumType { name, items });
                } else if let Some(r) = st.children().find(|n| n.has_tag_name("Real"))
                    && let Some(u) = r.attribute("unit")
                {
                    type_units.insert(name, u.to_string());
                }
            }
        }

        let mv = child("ModelVariables").context("modelDescription.xml: no <ModelVariables>")?;
        let mut variables = Vec::new();
        for sv in mv.children().filter(|n| n.has_tag_name("ScalarVariable")) {
            let name = sv
                .attribute("name")
                .context("a ScalarVariable has no name")?
                .to_string();
            let what = format!("variable `{name}`");
            let vr = sv
                .attribute("valueReference")
                .and_then(|v| v.trim().parse::<u32>().ok())
                .with_context(|| format!("{what}: no valid valueReference"))?;
            let causality = match sv.attribute("causality") {
                None => Causality::Local,
                Some(c) => {
                    Causality::from_name(c).with_context(|| format!("{what}: causality=\"{c}\""))?
                }
            };
            let elem = sv
                .children()
                .find(|n| n.is_element())
                .with_context(|| format!("{what}: no type element (Real, Integer, ...)"))?;
            let ty = match VarType::from_name(elem.tag_name().name()) {
                Some(ty) => ty,
                None => bail!("{what}: unknown type element <{}>", elem.tag_name().name()),
            };
            let variability = match sv.attribute("variability") {
                None if ty == VarType::Real => Variability::Continuous,
                None => Variability::Discrete,
                Some(v) => Variability::from_name(v)
                    .with_context(|| format!("{what}: variability=\"{v}\""))?,
            };
            let declared_type = elem.attribute("declaredType").map(str::to_string);
            let unit = elem.attribute("unit").map(str::to_string).or_else(|| {
                declared_type
                    .as_ref()
                    .and_then(|t| type_units.get(t).cloned())
            });
            let start = match elem.attribute("start") {
                None => None,
                Some(s) => Some(match ty {
                    VarType::Real => Scalar::Real(
                        s.trim()
                            .parse()
                            .with_context(|| format!("{what}: start=\"{s}\""))?,
                    ),
                    VarType::Integer | VarType::Enumeration => Scalar::Integer(
                        s.trim()
                            .parse()
                            .with_context(|| format!("{what}: start=\"{s}\""))?,
                    ),
                    VarType::Boolean => Scalar::Boolean(matches!(s.trim(), "true" | "1")),
                    VarType::String => Scalar::String(s.to_string()),
                }),
            };
            if ty == VarType::Enumeration {
                let t = declared_type
                    .as_deref()
                    .with_context(|| format!("{what}: an Enumeration needs a declaredType"))?;
                if !enums.contains_key(t) {
                    bail!("{what}: declaredType=\"{t}\" is not an enumeration of TypeDefinitions");
                }
            }
            variables.push(Variable {
                name,
                vr,
                ty,
                causality,
                variability,
                initial: sv.attribute("initial").map(str::to_string),
                unit,
                declared_type,
                start,
                description: sv.attribute("description").unwrap_or("").to_string(),
            });
        }
        ModelDescription::assemble(
            root,
            cs,
            &FMI2,
            Parts {
                model_identifier,
                default_experiment,
                variables,
                units,
                enums,
                fmi3: None,
            },
        )
    }

    /// The description from what the 2.0 and 3.0 readers parsed their own way (`parts`) and
    /// the root's and `<CoSimulation>`'s attributes, read under the version's `spelling`.
    pub(crate) fn assemble(
        root: roxmltree::Node,
        cs: roxmltree::Node,
        spelling: &Spelling,
        parts: Parts,
    ) -> Result<ModelDescription> {
        let by_name = parts
            .variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Ok(ModelDescription {
            fmi_version: root.attribute("fmiVersion").unwrap_or("").to_string(),
            model_name: root.attribute("modelName").unwrap_or("").to_string(),
            guid: root
                .attribute(spelling.token)
                .with_context(|| format!("modelDescription.xml has no {}", spelling.token))?
                .to_string(),
            description: root.attribute("description").unwrap_or("").to_string(),
            generation_tool: root.attribute("generationTool").unwrap_or("").to_string(),
            model_identifier: parts.model_identifier,
            can_handle_variable_step: attr_bool(cs, "canHandleVariableCommunicationStepSize"),
            can_get_and_set_state: attr_bool(cs, spelling.get_and_set_state),
            can_serialize_state: attr_bool(cs, spelling.serialize_state),
            can_interpolate_inputs: spelling
                .interpolate_inputs
                .is_some_and(|a| attr_bool(cs, a)),
            max_output_derivative_order: cs
                .attribute("maxOutputDerivativeOrder")
                .and_then(|s| s.parse().ok())
                .unwrap_or(0),
            needs_execution_tool: attr_bool(cs, "needsExecutionTool"),
            can_be_instantiated_only_once_per_process: attr_bool(
                cs,
                "canBeInstantiatedOnlyOncePerProcess",
            ),
            default_experiment: parts.default_experiment,
            variables: parts.variables,
            units: parts.units,
            enums: parts.enums,
            fmi3: parts.fmi3,
            by_name,
        })
    }

    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    pub fn has(&self, name: &str) -> bool {
        self.by_name.contains_key(name)
    }

    pub fn enum_type(&self, v: &Variable) -> Option<&EnumType> {
        v.declared_type.as_ref().and_then(|t| self.enums.get(t))
    }

    /// Whether a start value may be given for `v` (a parameter, an input, or a variable with
    /// initial = exact/approx; FMI 2.0.4 section 2.2.7).
    pub fn settable_start(v: &Variable) -> Result<(), String> {
        if v.variability == Variability::Constant {
            return Err("it is a constant".into());
        }
        match v.causality {
            Causality::Parameter | Causality::Input => Ok(()),
            Causality::CalculatedParameter => {
                Err("it is a calculatedParameter, computed by the FMU".into())
            }
            Causality::Independent => Err("it is the independent variable".into()),
            Causality::Output | Causality::Local => match v.initial.as_deref() {
                Some("exact" | "approx") => Ok(()),
                _ => Err(format!(
                    "it is an {} computed by the FMU (initial = calculated)",
                    v.causality.name()
                )),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{abc}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="M" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/></Enumeration></SimpleType>
    <SimpleType name="Force"><Real unit="N"/></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input"><Real start="0" declaredType="Force"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="2" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="3" causality="output"><Real unit="N"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;

    #[test]
    fn reads_units_enums_and_default_experiment() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.guid, "{abc}");
        assert_eq!(md.default_experiment.step, Some(0.001));
        assert!(md.can_handle_variable_step);
        let u = md.variable("u").unwrap();
        assert_eq!(u.unit.as_deref(), Some("N"));
        assert_eq!(u.variability, Variability::Continuous);
        let m = md.variable("mode").unwrap();
        assert_eq!(md.enum_type(m).unwrap().value_of("b"), Some(2));
        assert_eq!(m.start, Some(Scalar::Integer(2)));
        assert!(ModelDescription::settable_start(md.variable("y").unwrap()).is_err());
    }
}
