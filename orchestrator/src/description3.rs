//! An FMI 3.0 modelDescription.xml (FMI 3.0.1 section 2.4) read into the master's scalar
//! view: every one-dimensional array `q` of `<Dimension start="7"/>` is presented as the
//! scalars `q[1]`..`q[7]` (the structured names FMI 2.0 FMUs use), each knowing which array
//! and which element it is ([`Layout3`]), so plans, names and scenarios are version-blind.
//! [`parse_any`] picks the 2.0 or the 3.0 reader from `fmiVersion`.

use std::collections::HashMap;

use anyhow::{Context, Result, bail};

use crate::description::{
    Array3, Causality, EnumType, FMI3, Layout3, ModelDescription, Parts, Scalar, Type3,
    Variability, Variable, parse_default_experiment, parse_units,
};

/// Elements an array may have (bounds the memory a description can ask for).
pub const MAX_ELEMENTS: usize = 1 << 20;

/// Reads a 2.0 or a 3.0 modelDescription.xml.
pub fn parse_any(xml: &str) -> Result<ModelDescription> {
    let doc =
        roxmltree::Document::parse(xml).context("modelDescription.xml is not well-formed XML")?;
    let root = doc.root_element();
    match root.attribute("fmiVersion") {
        Some(v) if v.starts_with("3.") => parse(root),
        _ => ModelDescription::parse(xml),
    }
}

/// The FMI 3.0 reader (root = `<fmiModelDescription fmiVersion="3.x">`).
fn parse(root: roxmltree::Node) -> Result<ModelDescription> {
    let child = |name: &str| root.children().find(|n| n.has_tag_name(name));
    let Some(cs) = child("CoSimulation") else {
        let others: Vec<&str> = ["ModelExchange", "ScheduledExecution"]
            .into_iter()
            .filter(|k| child(k).is_some())
            .collect();
        bail!(
            "modelDescription.xml: an FMI 3.0 {} FMU without <CoSimulation>; this master runs \
             Co-Simulation FMUs only",
            if others.is_empty() {
                "".to_string()
            } else {
                others.join(" and ") + "-only"
            }
        );
    };
    let model_identifier = cs
        .attribute("modelIdentifier")
        .context("<CoSimulation> has no modelIdentifier")?
        .to_string();
    let enums = enumeration_types(child("TypeDefinitions"))?;
    let type_units = float_type_units(child("TypeDefinitions"));
    let mv = child("ModelVariables").context("modelDescription.xml: no <ModelVariables>")?;

    // Dimensions may name a structural parameter or constant by value reference.
    let nodes: Vec<roxmltree::Node> = mv.children().filter(|n| n.is_element()).collect();
    let by_vr: HashMap<u32, roxmltree::Node> = nodes
        .iter()
        .filter_map(|n| Some((n.attribute("valueReference")?.trim().parse().ok()?, *n)))
        .collect();

    let mut layout = Layout3::default();
    let mut variables = Vec::new();
    for node in nodes {
        let name = node
            .attribute("name")
            .context("a variable of <ModelVariables> has no name")?
            .to_string();
        let what = format!("variable `{name}`");
        let causality = match node.attribute("causality") {
            // Structural parameters are set in Configuration Mode, which this master does not
            // enter: they keep their start values and are not presented.
            Some("structuralParameter") => continue,
            None => Causality::Local,
            Some(c) => {
                Causality::from_name(c).with_context(|| format!("{what}: causality=\"{c}\""))?
            }
        };
        let tag = node.tag_name().name();
        let ty = Type3::from_name(tag).with_context(|| {
            format!(
                "{what}: type <{tag}> is not imported (this master reads Float64, Int32, Int64, \
                 Boolean, Enumeration and String)"
            )
        })?;
        let vr = node
            .attribute("valueReference")
            .and_then(|v| v.trim().parse::<u32>().ok())
            .with_context(|| format!("{what}: no valid valueReference"))?;
        let variability = match node.attribute("variability") {
            None if ty == Type3::Float64 => Variability::Continuous,
            None => Variability::Discrete,
            Some(v) => {
                Variability::from_name(v).with_context(|| format!("{what}: variability=\"{v}\""))?
            }
        };
        let dimension = dimension(node, &by_vr, &what)?;
        let declared_type = node.attribute("declaredType").map(str::to_string);
        if ty == Type3::Enumeration {
            let t = declared_type
                .as_deref()
                .with_context(|| format!("{what}: an Enumeration needs a declaredType"))?;
            if !enums.contains_key(t) {
                bail!("{what}: declaredType=\"{t}\" is not an EnumerationType of TypeDefinitions");
            }
        }
        if ty == Type3::String && dimension.is_some() {
            bail!("{what}: String arrays are not imported");
        }
        let len = dimension.unwrap_or(1);
        let starts = starts(node, ty, len, &what)?;
        let unit = node.attribute("unit").map(str::to_string).or_else(|| {
            declared_type
                .as_ref()
                .and_then(|t| type_units.get(t).cloned())
        });
        let array = layout.arrays.len();
        layout.arrays.push(Array3 {
            name: name.clone(),
            vr,
            ty,
            dimension,
            first: variables.len(),
        });
        for (k, start) in (0..len).zip(starts.into_iter().map(Some).chain(std::iter::repeat(None)))
        {
            layout.element.push((array, k));
            variables.push(Variable {
                name: match dimension {
                    None => name.clone(),
                    Some(_) => format!("{name}[{}]", k + 1),
                },
                vr: u32::try_from(variables.len()).context("too many variables")?,
                ty: ty.channel(),
                causality,
                variability,
                initial: node.attribute("initial").map(str::to_string),
                unit: unit.clone(),
                declared_type: declared_type.clone(),
                start,
                description: node.attribute("description").unwrap_or("").to_string(),
            });
        }
        if variables.len() > MAX_ELEMENTS {
            bail!("modelDescription.xml: more than {MAX_ELEMENTS} scalar elements");
        }
    }
    ModelDescription::assemble(
        root,
        cs,
        &FMI3,
        Parts {
            model_identifier,
            default_experiment: parse_default_experiment(child("DefaultExperiment"))?,
            variables,
            units: parse_units(child("UnitDefinitions"))?,
            enums,
            fmi3: Some(layout),
        },
    )
}

/// The number of elements of `node`: `None` for a scalar, `Some(n)` for one `<Dimension>`
/// with `start="n"` or `valueReference` of a variable whose start is n (section 2.4.7.8).
fn dimension(
    node: roxmltree::Node,
    by_vr: &HashMap<u32, roxmltree::Node>,
    what: &str,
) -> Result<Option<usize>> {
    let dims: Vec<roxmltree::Node> = node
        .children()
        .filter(|n| n.has_tag_name("Dimension"))
        .collect();
    let d = match dims.as_slice() {
        [] => return Ok(None),
        [d] => *d,
        _ => bail!(
            "{what}: {} <Dimension> elements; only one-dimensional arrays are imported",
            dims.len()
        ),
    };
    let n: u64 = match (d.attribute("start"), d.attribute("valueReference")) {
        (Some(s), None) => s
            .trim()
            .parse()
            .with_context(|| format!("{what}: <Dimension start=\"{s}\"> is not a count"))?,
        (None, Some(r)) => {
            let r: u32 = r
                .trim()
                .parse()
                .with_context(|| format!("{what}: <Dimension valueReference=\"{r}\">"))?;
            let p = by_vr.get(&r).with_context(|| {
                format!("{what}: <Dimension valueReference=\"{r}\"> names no variable")
            })?;
            let s = p.attribute("start").with_context(|| {
                format!("{what}: the dimension variable of valueReference {r} has no start")
            })?;
            s.trim().parse().with_context(|| {
                format!("{what}: the dimension variable of valueReference {r} has start=\"{s}\"")
            })?
        }
        _ => bail!("{what}: a <Dimension> needs exactly one of start and valueReference"),
    };
    if n == 0 || n > MAX_ELEMENTS as u64 {
        bail!("{what}: dimension {n} is outside 1..={MAX_ELEMENTS}");
    }
    Ok(Some(n as usize))
}

/// The start values of the `len` elements (row-major, whitespace-separated; section 2.4.7.5).
fn starts(node: roxmltree::Node, ty: Type3, len: usize, what: &str) -> Result<Vec<Scalar>> {
    if ty == Type3::String {
        return Ok(node
            .children()
            .find(|n| n.has_tag_name("Start"))
            .and_then(|s| s.attribute("value"))
            .map(|v| vec![Scalar::String(v.to_string())])
            .unwrap_or_default());
    }
    let Some(text) = node.attribute("start") else {
        return Ok(Vec::new());
    };
    let words: Vec<&str> = text.split_whitespace().collect();
    if words.len() != len {
        bail!(
            "{what}: start has {} value(s) for {len} element(s){}",
            words.len(),
            if len == 1 {
                " (an array needs a <Dimension>)"
            } else {
                ""
            }
        );
    }
    words
        .iter()
        .map(|w| {
            Ok(match ty {
                Type3::Float64 => Scalar::Real(
                    w.parse()
                        .with_context(|| format!("{what}: start value `{w}`"))?,
                ),
                Type3::Boolean => Scalar::Boolean(match *w {
                    "true" | "1" => true,
                    "false" | "0" => false,
                    _ => bail!("{what}: start value `{w}` is not a Boolean"),
                }),
                _ => Scalar::Integer(
                    w.parse::<i64>()
                        .ok()
                        .and_then(|i| i32::try_from(i).ok())
                        .with_context(|| {
                            format!("{what}: start value `{w}` is not an integer in the i32 range")
                        })?,
                ),
            })
        })
        .collect()
}

/// `EnumerationType`s of TypeDefinitions (section 2.4.4); item values must fit an i32,
/// the master's Integer channel.
fn enumeration_types(td: Option<roxmltree::Node>) -> Result<HashMap<String, EnumType>> {
    let mut enums = HashMap::new();
    for t in td
        .into_iter()
        .flat_map(|td| td.children())
        .filter(|n| n.has_tag_name("EnumerationType"))
    {
        let name = t.attribute("name").unwrap_or("").to_string();
        let mut items = Vec::new();
        for it in t.children().filter(|n| n.has_tag_name("Item")) {
            let item = it.attribute("name").unwrap_or("").to_string();
            let value = it
                .attribute("value")
                .and_then(|v| v.trim().parse::<i64>().ok())
                .and_then(|v| i32::try_from(v).ok())
                .with_context(|| {
                    format!("enumeration {name}: item {item} has no value in the i32 range")
                })?;
            items.push((item, value));
        }
        enums.insert(name.clone(), EnumType { name, items });
    }
    Ok(enums)
}

/// The unit each `Float64Type` gives the variables declared with it.
fn float_type_units(td: Option<roxmltree::Node>) -> HashMap<String, String> {
    td.into_iter()
        .flat_map(|td| td.children())
        .filter(|n| n.has_tag_name("Float64Type"))
        .filter_map(|t| {
            Some((
                t.attribute("name")?.to_string(),
                t.attribute("unit")?.to_string(),
            ))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::VarType;

    fn md(vars: &str) -> String {
        format!(
            r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{{t}}">
  <CoSimulation modelIdentifier="M" canGetAndSetFMUState="true"/>
  <TypeDefinitions>
    <Float64Type name="Len" unit="m"/>
    <EnumerationType name="Mode"><Item name="a" value="1"/><Item name="b" value="2"/></EnumerationType>
  </TypeDefinitions>
  <ModelVariables>{vars}</ModelVariables>
</fmiModelDescription>"#
        )
    }

    /// Section 2.4.7.8: an array of `<Dimension start="3"/>` with a row-major start list
    /// becomes three scalars named as FMI 2.0 structured names, each knowing its element.
    #[test]
    fn arrays_become_structured_scalars() {
        let x = md(r#"
    <Float64 name="p" valueReference="7" causality="input" declaredType="Len" start="1 2.5 -3"><Dimension start="3"/></Float64>
    <Int64 name="n" valueReference="9" causality="parameter" variability="fixed" start="4"/>
    <Enumeration name="mode" valueReference="10" causality="parameter" variability="fixed" declaredType="Mode" start="2"/>
    <Boolean name="b" valueReference="11" causality="output"><Dimension valueReference="12"/></Boolean>
    <UInt64 name="nb" valueReference="12" causality="structuralParameter" variability="fixed" start="2"/>"#);
        let d = parse_any(&x).unwrap();
        assert_eq!(d.guid, "{t}");
        assert!(d.can_get_and_set_state);
        let names: Vec<&str> = d.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["p[1]", "p[2]", "p[3]", "n", "mode", "b[1]", "b[2]"]);
        let p2 = d.variable("p[2]").unwrap();
        assert_eq!(p2.start, Some(Scalar::Real(2.5)));
        assert_eq!(p2.unit.as_deref(), Some("m"));
        assert_eq!(p2.variability, Variability::Continuous);
        let l = d.fmi3.as_ref().unwrap();
        assert_eq!(l.element[p2.vr as usize], (0, 1));
        assert_eq!(l.arrays[0].vr, 7);
        assert_eq!(l.arrays[3].dimension, Some(2));
        assert_eq!(d.variable("n").unwrap().ty, VarType::Integer);
        assert_eq!(d.variable("mode").unwrap().start, Some(Scalar::Integer(2)));
        assert_eq!(
            d.variable("b[2]").unwrap().variability,
            Variability::Discrete
        );
    }

    /// The errors the issue names: a Model Exchange-only FMU, an array start without a
    /// `<Dimension>`, a `<Dimension>` naming no variable, a start list of the wrong length.
    #[test]
    fn bad_descriptions_say_what_is_wrong() {
        let me = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t">
  <ModelExchange modelIdentifier="M"/><ModelVariables/></fmiModelDescription>"#;
        let e = format!("{:#}", parse_any(me).unwrap_err());
        assert!(
            e.contains("ModelExchange-only") && e.contains("Co-Simulation"),
            "{e}"
        );
        let cases = [
            (
                r#"<Float64 name="p" valueReference="1" start="1 2 3"/>"#,
                "start has 3 value(s) for 1 element(s) (an array needs a <Dimension>)",
            ),
            (
                r#"<Float64 name="p" valueReference="1"><Dimension valueReference="99"/></Float64>"#,
                "<Dimension valueReference=\"99\"> names no variable",
            ),
            (
                r#"<Float64 name="p" valueReference="1" start="1 2"><Dimension start="3"/></Float64>"#,
                "start has 2 value(s) for 3 element(s)",
            ),
            (
                r#"<Float64 name="p" valueReference="1"><Dimension/></Float64>"#,
                "exactly one of start and valueReference",
            ),
            (
                r#"<Float64 name="p" valueReference="1"><Dimension start="0"/></Float64>"#,
                "dimension 0 is outside",
            ),
            (
                r#"<UInt8 name="p" valueReference="1"/>"#,
                "type <UInt8> is not imported",
            ),
        ];
        for (vars, want) in cases {
            let e = format!("{:#}", parse_any(&md(vars)).unwrap_err());
            assert!(
                e.contains("variable `p`") && e.contains(want),
                "{vars}: {e}"
            );
        }
    }
}
