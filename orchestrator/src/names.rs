//! Variable references of a scenario: `instance.variable`, with an optional element range
//! `instance.q[1..7]` or a single element `instance.q[3]` (FMI structured naming: vector
//! elements are `name[1]`..`name[N]`).

use std::fmt;

/// A parsed reference `instance.base[range]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VarRef {
    pub instance: String,
    /// The variable name without the trailing element range (may contain dots: `solver.method`).
    pub base: String,
    pub elements: Elements,
}

/// Which elements a reference names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Elements {
    /// `name`: the scalar `name`, or, when there is none, every element `name[1]..name[N]`.
    Whole,
    /// `name[i]`.
    One(u32),
    /// `name[a..b]`, inclusive on both ends.
    Range(u32, u32),
}

impl fmt::Display for VarRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.instance, self.base)?;
        match self.elements {
            Elements::Whole => Ok(()),
            Elements::One(i) => write!(f, "[{i}]"),
            Elements::Range(a, b) => write!(f, "[{a}..{b}]"),
        }
    }
}

/// Splits a trailing `[i]` or `[a..b]` off a variable name.
pub fn split_elements(name: &str) -> Result<(&str, Elements), String> {
    let name = name.trim();
    let Some(open) = name.rfind('[') else {
        return Ok((name, Elements::Whole));
    };
    let Some(inner) = name[open + 1..].strip_suffix(']') else {
        return Err(format!(
            "`{name}`: an element range must end the name, as in `q[1..7]`"
        ));
    };
    let base = &name[..open];
    if base.is_empty() {
        return Err(format!("`{name}`: no variable name before `[`"));
    }
    let index = |s: &str| -> Result<u32, String> {
        s.trim()
            .parse::<u32>()
            .ok()
            .filter(|i| *i >= 1)
            .ok_or_else(|| format!("`{name}`: `{s}` is not an element index (1, 2, ...)"))
    };
    let elements = match inner.split_once("..") {
        Some((a, b)) => {
            let (a, b) = (index(a)?, index(b)?);
            if b < a {
                return Err(format!(
                    "`{name}`: the range {a}..{b} is empty (write the lower index first)"
                ));
            }
            Elements::Range(a, b)
        }
        None => Elements::One(index(inner)?),
    };
    Ok((base, elements))
}

impl VarRef {
    /// Parses `instance.variable[range]`; the instance is the part before the first dot.
    pub fn parse(text: &str) -> Result<VarRef, String> {
        let text = text.trim();
        let Some((instance, rest)) = text.split_once('.') else {
            return Err(format!("`{text}`: expected `instance.variable`"));
        };
        if instance.is_empty() || rest.is_empty() {
            return Err(format!("`{text}`: expected `instance.variable`"));
        }
        let (base, elements) = split_elements(rest)?;
        Ok(VarRef {
            instance: instance.to_string(),
            base: base.to_string(),
            elements,
        })
    }

    /// The element names this reference stands for, given a lookup of the instance's
    /// variables (`Whole` expands to the scalar or else to every element `base[1..N]`).
    pub fn expand(&self, exists: impl Fn(&str) -> bool) -> Result<Vec<String>, String> {
        expand_name(&self.base, self.elements, exists).map_err(|e| format!("`{self}`: {e}"))
    }
}

/// Expands `base` with `elements` to variable names checked with `exists`.
pub fn expand_name(
    base: &str,
    elements: Elements,
    exists: impl Fn(&str) -> bool,
) -> Result<Vec<String>, String> {
    let element = |i: u32| format!("{base}[{i}]");
    match elements {
        Elements::Whole if exists(base) => Ok(vec![base.to_string()]),
        Elements::Whole => {
            let names: Vec<String> = (1..).map(element).take_while(|n| exists(n)).collect();
            if names.is_empty() {
                Err(format!("no variable `{base}` (nor `{base}[1]`)"))
            } else {
                Ok(names)
            }
        }
        Elements::One(i) => {
            let n = element(i);
            if exists(&n) {
                Ok(vec![n])
            } else {
                Err(format!("no variable `{n}`"))
            }
        }
        Elements::Range(a, b) => {
            let names: Vec<String> = (a..=b).map(element).collect();
            match names.iter().find(|n| !exists(n)) {
                Some(missing) => Err(format!("no variable `{missing}`")),
                None => Ok(names),
            }
        }
    }
}

/// Joins runs of consecutive elements of one vector into ranges, keeping the order:
/// `q[1]`, `q[2]`, `q[3]`, `u`, `e[2]` -> `q[1..3]`, `u`, `e[2]` (the short form of a list of
/// variable names, in the reference syntax).
pub fn compact(names: &[&str]) -> Vec<String> {
    // (base, first, last) of element runs; whole names have no indices.
    let mut runs: Vec<(&str, Option<(u32, u32)>)> = Vec::new();
    for name in names {
        let (base, index) = match split_elements(name) {
            Ok((base, Elements::One(i))) => (base, Some(i)),
            _ => (*name, None),
        };
        if let (Some(i), Some((last_base, Some((_, b))))) = (index, runs.last_mut())
            && *last_base == base
            && b.checked_add(1) == Some(i)
        {
            *b = i;
            continue;
        }
        runs.push((base, index.map(|i| (i, i))));
    }
    runs.into_iter()
        .map(|(base, range)| match range {
            None => base.to_string(),
            Some((a, b)) if a == b => format!("{base}[{a}]"),
            Some((a, b)) => format!("{base}[{a}..{b}]"),
        })
        .collect()
}

/// A connection `from -> to`.
pub fn parse_connection(text: &str) -> Result<(VarRef, VarRef), String> {
    let Some((from, to)) = text.split_once("->") else {
        return Err(format!(
            "`{text}`: expected `instance.output -> instance.input`"
        ));
    };
    Ok((VarRef::parse(from)?, VarRef::parse(to)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_ranges_and_elements() {
        let r = VarRef::parse("plant.q[1..7]").unwrap();
        assert_eq!(
            (r.instance.as_str(), r.base.as_str(), r.elements),
            ("plant", "q", Elements::Range(1, 7))
        );
        let r = VarRef::parse(" controller.mode.init ").unwrap();
        assert_eq!(
            (r.instance.as_str(), r.base.as_str(), r.elements),
            ("controller", "mode.init", Elements::Whole)
        );
        let r = VarRef::parse("c.gain[3]").unwrap();
        assert_eq!(r.elements, Elements::One(3));
        assert_eq!(r.to_string(), "c.gain[3]");
        for bad in [
            "plant",
            ".q",
            "plant.",
            "p.q[0]",
            "p.q[3..1]",
            "p.q[1..x]",
            "p.q[1",
            "p.[1]",
        ] {
            assert!(VarRef::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn expands_against_a_model() {
        let vars = ["q[1]", "q[2]", "q[3]", "u"];
        let exists = |n: &str| vars.contains(&n);
        assert_eq!(
            VarRef::parse("a.q").unwrap().expand(exists).unwrap(),
            ["q[1]", "q[2]", "q[3]"]
        );
        assert_eq!(
            VarRef::parse("a.q[2..3]").unwrap().expand(exists).unwrap(),
            ["q[2]", "q[3]"]
        );
        assert_eq!(VarRef::parse("a.u").unwrap().expand(exists).unwrap(), ["u"]);
        let e = VarRef::parse("a.q[2..4]")
            .unwrap()
            .expand(exists)
            .unwrap_err();
        assert!(e.contains("q[4]"), "{e}");
        assert!(VarRef::parse("a.v").unwrap().expand(exists).is_err());
    }

    #[test]
    fn compacts_element_runs_into_ranges() {
        let names = [
            "q[1]", "q[2]", "q[3]", "u", "e[2]", "e[4]", "e[5]", "f[1]", "tau.rate", "q[4]",
        ];
        assert_eq!(
            compact(&names),
            [
                "q[1..3]", "u", "e[2]", "e[4..5]", "f[1]", "tau.rate", "q[4]"
            ]
        );
        assert!(compact(&[]).is_empty());
    }

    #[test]
    fn parses_connections() {
        let (a, b) = parse_connection("plant.q[1..7] -> controller.q[1..7]").unwrap();
        assert_eq!(a.instance, "plant");
        assert_eq!(b.instance, "controller");
        assert!(parse_connection("plant.q controller.q").is_err());
    }
}
