//! SSP 1.0 parameter sets (.ssv): named values with their types, read with quick-xml.

use crate::fmi2::variables::VarType;
use crate::fmi2::{ModelInfo, Values, Variable};
use quick_xml::events::Event;
use std::path::Path;

#[derive(Clone, Debug, PartialEq)]
pub enum ParameterValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: ParameterValue,
    pub description: String,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct ParameterSet {
    pub name: String,
    pub parameters: Vec<Parameter>,
}

impl ParameterSet {
    pub fn read(path: &Path) -> Result<ParameterSet, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    pub fn parse(xml: &str) -> Result<ParameterSet, String> {
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut set = ParameterSet::default();
        let mut current: Option<(String, String)> = None;
        let mut saw_root = false;
        loop {
            let event = reader
                .read_event()
                .map_err(|e| format!("malformed XML at byte {}: {e}", reader.buffer_position()))?;
            let e = match &event {
                Event::Start(e) | Event::Empty(e) => e.clone(),
                Event::End(e) if e.local_name().as_ref() == b"Parameter" => {
                    if let Some((name, _)) = current.take() {
                        return Err(format!("ssv:Parameter '{name}' has no value element"));
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let attr = |key: &str| -> Option<String> {
                e.attributes()
                    .flatten()
                    .find(|a| a.key.local_name().as_ref() == key.as_bytes())
                    .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
            };
            let local = e.local_name();
            match local.as_ref() {
                b"ParameterSet" => {
                    saw_root = true;
                    set.name = attr("name").ok_or("ssv:ParameterSet has no name")?;
                }
                b"Parameter" => {
                    let name = attr("name").ok_or("an ssv:Parameter has no name")?;
                    current = Some((name, attr("description").unwrap_or_default()));
                }
                kind @ (b"Real" | b"Float64" | b"Integer" | b"Int32" | b"Boolean" | b"String") => {
                    let Some((name, description)) = current.take() else { continue };
                    let text = attr("value").ok_or_else(|| format!("ssv:Parameter '{name}' has no value"))?;
                    let bad = |what: &str| format!("ssv:Parameter '{name}': '{text}' is not {what}");
                    let value = match kind {
                        b"Real" | b"Float64" => ParameterValue::Real(text.trim().parse().map_err(|_| bad("a number"))?),
                        b"Integer" | b"Int32" => ParameterValue::Integer(text.trim().parse().map_err(|_| bad("an integer"))?),
                        b"Boolean" => ParameterValue::Boolean(match text.trim() {
                            "true" | "1" => true,
                            "false" | "0" => false,
                            _ => return Err(bad("a boolean")),
                        }),
                        _ => ParameterValue::String(text),
                    };
                    set.parameters.push(Parameter { name, value, description });
                }
                _ => {}
            }
        }
        if !saw_root {
            return Err("no ssv:ParameterSet element".into());
        }
        Ok(set)
    }

    pub fn get(&self, name: &str) -> Option<&ParameterValue> {
        self.parameters.iter().find(|p| p.name == name).map(|p| &p.value)
    }

    /// Writes the set into the values of an FMU table (by name, types checked), as a master's
    /// fmi2SetXXX calls would before initialization.
    pub fn apply(&self, info: &ModelInfo, values: &mut Values) -> Result<(), String> {
        for p in &self.parameters {
            let v = info
                .by_name(&p.name)
                .ok_or_else(|| format!("{}: {} has no variable '{}'", self.name, info.model_identifier, p.name))?;
            set_value(values, v, &p.value).map_err(|e| format!("{}: {e}", self.name))?;
        }
        Ok(())
    }
}

/// Writes one value into the values of an FMU table, the types checked (an Integer may set a
/// Real), as fmi2SetXXX before initialization would.
pub fn set_value(values: &mut Values, v: &Variable, value: &ParameterValue) -> Result<(), String> {
    let i = v.vr as usize;
    match (value, v.var_type) {
        (ParameterValue::Real(x), VarType::Real) => values.reals[i] = *x,
        (ParameterValue::Integer(x), VarType::Integer) => values.integers[i] = *x,
        (ParameterValue::Integer(x), VarType::Real) => values.reals[i] = *x as f64,
        (ParameterValue::Boolean(x), VarType::Boolean) => values.booleans[i] = *x,
        (ParameterValue::String(x), VarType::String) => values.strings[i] = x.clone(),
        (value, t) => return Err(format!("'{}' is a {t:?}, the set gives {value:?}", v.name)),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_values_of_every_type_and_refuses_bad_ones() {
        let xml = r#"<?xml version="1.0"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="e6">
  <ssv:Parameters>
    <ssv:Parameter name="bore"><ssv:Real value="0.0762"/></ssv:Parameter>
    <ssv:Parameter name="speed_mode" description="assumed"><ssv:Integer value="1"/></ssv:Parameter>
    <ssv:Parameter name="flag"><ssv:Boolean value="true"/></ssv:Parameter>
    <ssv:Parameter name="table"><ssv:String value="a &amp; b.csv"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#;
        let set = ParameterSet::parse(xml).unwrap();
        assert_eq!(set.name, "e6");
        assert_eq!(set.get("bore"), Some(&ParameterValue::Real(0.0762)));
        assert_eq!(set.get("speed_mode"), Some(&ParameterValue::Integer(1)));
        assert_eq!(set.parameters[1].description, "assumed");
        assert_eq!(set.get("flag"), Some(&ParameterValue::Boolean(true)));
        assert_eq!(set.get("table"), Some(&ParameterValue::String("a & b.csv".into())));
        let bad = xml.replace("0.0762", "wide");
        assert!(ParameterSet::parse(&bad).unwrap_err().contains("'bore': 'wide' is not a number"));
        let missing = xml.replace(r#"<ssv:Real value="0.0762"/>"#, "");
        assert!(ParameterSet::parse(&missing).unwrap_err().contains("'bore' has no value element"));
        assert!(ParameterSet::parse("<x/>").unwrap_err().contains("no ssv:ParameterSet"));
        assert!(ParameterSet::parse("<ssv:ParameterSet name='a'><oops></ssv:ParameterSet>").is_err());
    }
}
