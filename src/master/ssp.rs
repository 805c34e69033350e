//! SSP 1.0 system structure descriptions read into a [`System`]: a `.ssd` file with its FMUs
//! beside it, or a `.ssp` archive (a zip with `SystemStructure.ssd` at its root and the FMUs and
//! parameter sets under `resources/`).
//!
//! What is read:
//! - `ssd:Component` (FMU components): `name`, `source` (relative to the .ssd; a file that is not
//!   there is looked for by file name in each of the search directories), their `ssd:Connectors`
//!   (kind, `ssc:Real unit`), and their `ssd:ParameterBindings`;
//! - `ssd:ParameterBinding` on a component or on the system, from a `.ssv` file (`source`) or
//!   inline (`ssd:ParameterValues/ssv:ParameterSet`), with the `prefix` prepended to every name
//!   as the standard says. Names are then resolved hierarchically: on the system, `comp.var`
//!   binds `var` of component `comp`; on a component, a prefixed name that starts with the
//!   component's own name and a dot addresses the component itself, so that part is dropped
//!   (prefix `"crank."` on component `crank` binds the bare names of the set). Component bindings
//!   come first in document order, then the system's (which the standard gives precedence);
//! - `ssd:Connection`: direction from the connector kinds (output → input, whichever end is the
//!   start), an `ssc:LinearTransformation`, and unit conversion between connectors that declare
//!   different units (from `ssd:Units`, unless `suppressUnitConversion`), folded into
//!   `to = factor · from + offset` with the unit conversion applied first;
//! - `ssd:DefaultExperiment` (`startTime` default 0; without `stopTime` there is no default
//!   experiment);
//! - the master's settings: an `ssc:Annotation type="org.tribodyn.master"` on the root, the
//!   system or the default experiment, holding one element whose attributes are the settings.
//!
//! What is rejected with an error: nested systems, SSD/SSP components, signal dictionaries,
//! connections to the system's own connectors, array connectors and indices, mapping
//! transformations, parameter mappings, `sourceBase="component"`, URIs with a scheme other than
//! `file:`, Model Exchange components, and anything malformed.

use super::ssv::ParameterSet;
use crate::fmi2::resource_uri::{self, PathStyle};
use super::system::{Component, Connection, Declared, Experiment, System};
use quick_xml::events::{BytesStart, Event};
use quick_xml::name::ResolveResult;
use quick_xml::NsReader;
use std::collections::{BTreeMap, HashMap};
use std::io::Cursor;
use std::path::{Path, PathBuf};

pub const SSD_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const SSC_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const SSV_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// The `type` of the annotation that carries the master's settings.
pub const MASTER_ANNOTATION: &str = "org.tribodyn.master";
/// The name of the system structure description at the root of a .ssp archive.
pub const SSP_ROOT_SSD: &str = "SystemStructure.ssd";

impl System {
    /// A .ssp archive (zip with SystemStructure.ssd at its root, resources/ with the FMUs) or a
    /// .ssd file with its FMUs beside it. FMUs not found where the SSD says are looked for in
    /// `target/fmu` of the current directory.
    pub fn read(path: &Path) -> Result<System, String> {
        let search = vec![std::env::current_dir()
            .map(|d| d.join("target").join("fmu"))
            .unwrap_or_else(|_| PathBuf::from("target/fmu"))];
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let is_ssp =
            bytes.starts_with(b"PK\x03\x04") || path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
        if is_ssp {
            return read_archive(path, bytes, &search);
        }
        let text = String::from_utf8(bytes).map_err(|_| format!("{}: not UTF-8 text", path.display()))?;
        let base = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        parse_named(&text, &base, &search, &path.display().to_string())
    }

    /// Parses the text of a system structure description whose relative references resolve
    /// against `base_dir`; FMUs not found there are looked for by file name in `fmu_search`.
    pub fn parse_ssd(xml: &str, base_dir: &Path, fmu_search: &[PathBuf]) -> Result<System, String> {
        parse_named(xml, base_dir, fmu_search, &format!("SSD in {}", base_dir.display()))
    }
}

fn read_archive(path: &Path, bytes: Vec<u8>, search: &[PathBuf]) -> Result<System, String> {
    let shown = path.display();
    let mut archive =
        zip::ZipArchive::new(Cursor::new(bytes)).map_err(|e| format!("{shown}: not a readable SSP archive: {e}"))?;
    if archive.index_for_name(SSP_ROOT_SSD).is_none() {
        return Err(format!("{shown}: the archive has no {SSP_ROOT_SSD} at its root"));
    }
    let dir = unpack_directory().map_err(|e| format!("{shown}: cannot create a directory to unpack into: {e}"))?;
    let result = archive
        .extract(&dir)
        .map_err(|e| format!("{shown}: cannot unpack: {e}"))
        .and_then(|()| {
            let ssd = dir.join(SSP_ROOT_SSD);
            let text = std::fs::read_to_string(&ssd).map_err(|e| format!("{shown}!{SSP_ROOT_SSD}: {e}"))?;
            parse_named(&text, &dir, search, &format!("{shown}!{SSP_ROOT_SSD}"))
        });
    match result {
        Ok(mut system) => {
            system.unpacked = Some(dir);
            Ok(system)
        }
        Err(e) => {
            let _ = std::fs::remove_dir_all(&dir);
            Err(e)
        }
    }
}

fn unpack_directory() -> std::io::Result<PathBuf> {
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.subsec_nanos())
        .unwrap_or(0);
    let mut last = None;
    for _ in 0..16 {
        let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("tribodyn-ssp-{}-{n}-{nanos}", std::process::id()));
        match std::fs::create_dir(&dir) {
            Ok(()) => return Ok(dir),
            Err(e) => last = Some(e),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("no free name")))
}

// ---------------------------------------------------------------------------------------------
// A small element tree (the SSD is small and its parts refer to each other across the document).

struct Node {
    /// The namespace URI, empty when unbound.
    ns: String,
    /// The name as written, for messages.
    qname: String,
    local: String,
    /// Attributes by local name; namespace declarations are left out.
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
    /// Byte range of the element in the document, from `<` to after its end.
    start: usize,
    end: usize,
}

impl Node {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    fn children_named<'a>(&'a self, local: &'a str) -> impl Iterator<Item = &'a Node> + 'a {
        self.children.iter().filter(move |c| c.local == local)
    }

    fn child(&self, local: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.local == local)
    }
}

fn parse_tree(xml: &str) -> Result<Node, (usize, String)> {
    let mut reader = NsReader::from_str(xml);
    let mut stack: Vec<Node> = Vec::new();
    let mut root: Option<Node> = None;
    loop {
        let before = reader.buffer_position() as usize;
        let (ns, event) = match reader.read_resolved_event() {
            Ok((ns, event)) => (namespace_text(&ns), event),
            Err(e) => return Err((reader.error_position() as usize, format!("not well-formed XML: {e}"))),
        };
        let (element, empty) = match event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                let Some(mut node) = stack.pop() else {
                    return Err((before, "not well-formed XML: an end tag without a start tag".into()));
                };
                node.end = reader.buffer_position() as usize;
                attach(node, &mut stack, &mut root, before)?;
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let mut node = new_node(&element, ns).map_err(|e| (before, e))?;
        node.start = before;
        if empty {
            node.end = reader.buffer_position() as usize;
            attach(node, &mut stack, &mut root, before)?;
        } else {
            stack.push(node);
        }
    }
    if let Some(open) = stack.last() {
        return Err((
            open.start,
            format!("not well-formed XML: <{}> is never closed", open.qname),
        ));
    }
    root.ok_or((0, "not XML: the document has no element".into()))
}

fn namespace_text(ns: &ResolveResult) -> String {
    match ns {
        ResolveResult::Bound(ns) => String::from_utf8_lossy(ns.as_ref()).into_owned(),
        _ => String::new(),
    }
}

fn new_node(e: &BytesStart, ns: String) -> Result<Node, String> {
    let qname = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let local = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| format!("not well-formed XML: <{qname}> has a malformed attribute: {err}"))?;
        let key = a.key.as_ref();
        if key == b"xmlns" || key.starts_with(b"xmlns:") {
            continue;
        }
        let name = String::from_utf8_lossy(a.key.local_name().as_ref()).into_owned();
        let value = a
            .unescape_value()
            .map_err(|err| format!("not well-formed XML: attribute '{name}' of <{qname}>: {err}"))?
            .into_owned();
        attrs.push((name, value));
    }
    Ok(Node {
        ns,
        qname,
        local,
        attrs,
        children: Vec::new(),
        start: 0,
        end: 0,
    })
}

fn attach(node: Node, stack: &mut [Node], root: &mut Option<Node>, at: usize) -> Result<(), (usize, String)> {
    if let Some(parent) = stack.last_mut() {
        parent.children.push(node);
    } else if root.is_some() {
        return Err((
            at,
            format!("not well-formed XML: a second root element <{}>", node.qname),
        ));
    } else {
        *root = Some(node);
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------

/// Where errors point: the file (or archive member) and the line of the element.
struct Ctx<'a> {
    label: &'a str,
    xml: &'a str,
}

impl Ctx<'_> {
    fn line(&self, offset: usize) -> usize {
        let bytes = self.xml.as_bytes();
        bytes[..offset.min(bytes.len())].iter().filter(|&&b| b == b'\n').count() + 1
    }

    fn err(&self, node: &Node, msg: impl std::fmt::Display) -> String {
        format!(
            "{}: line {}: <{}>: {msg}",
            self.label,
            self.line(node.start),
            node.qname
        )
    }

    fn required<'n>(&self, node: &'n Node, key: &str) -> Result<&'n str, String> {
        node.attr(key)
            .ok_or_else(|| self.err(node, format!("the required attribute '{key}' is missing")))
    }

    fn number(&self, node: &Node, key: &str) -> Result<Option<f64>, String> {
        let Some(text) = node.attr(key) else { return Ok(None) };
        match text.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(self.err(node, format!("{key}=\"{text}\" is not a finite number"))),
        }
    }

    fn integer(&self, node: &Node, key: &str) -> Result<i32, String> {
        let Some(text) = node.attr(key) else { return Ok(0) };
        text.trim()
            .parse()
            .map_err(|_| self.err(node, format!("{key}=\"{text}\" is not an integer")))
    }

    fn boolean(&self, node: &Node, key: &str) -> Result<bool, String> {
        match node.attr(key).map(str::trim) {
            None | Some("false") | Some("0") => Ok(false),
            Some("true") | Some("1") => Ok(true),
            Some(other) => Err(self.err(node, format!("{key}=\"{other}\" is not a boolean"))),
        }
    }
}

fn parse_named(xml: &str, base_dir: &Path, fmu_search: &[PathBuf], label: &str) -> Result<System, String> {
    let xml = xml.strip_prefix('\u{feff}').unwrap_or(xml);
    let ctx = Ctx { label, xml };
    let root = parse_tree(xml).map_err(|(at, msg)| format!("{label}: line {}: {msg}", ctx.line(at)))?;
    Reader {
        ctx: &ctx,
        base_dir,
        fmu_search,
    }
    .system(&root)
}

/// The SSP connector kinds by the direction data flows through them.
#[derive(Clone, Copy, PartialEq)]
enum Flow {
    Out,
    In,
    Either,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum TypeClass {
    Real,
    Integer,
    Boolean,
    String,
    Binary,
    Clock,
}

struct Connector {
    name: String,
    kind: String,
    flow: Flow,
    type_class: Option<TypeClass>,
    unit: Option<String>,
}

struct Parsed {
    component: Component,
    connectors: Vec<Connector>,
}

/// An `ssc:Unit`: exponents of kg, m, s, A, K, mol, cd, rad and `SI = factor · value + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct UnitDef {
    exponents: [i32; 8],
    factor: f64,
    offset: f64,
}

const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

struct Reader<'a> {
    ctx: &'a Ctx<'a>,
    base_dir: &'a Path,
    fmu_search: &'a [PathBuf],
}

impl Reader<'_> {
    fn system(&self, root: &Node) -> Result<System, String> {
        let ctx = self.ctx;
        if root.local != "SystemStructureDescription" || root.ns != SSD_NAMESPACE {
            let ns = if root.ns.is_empty() {
                "no namespace".to_string()
            } else {
                format!("namespace {}", root.ns)
            };
            return Err(ctx.err(
                root,
                format!(
                    "the root element is <{}> in {ns}; expected ssd:SystemStructureDescription in {SSD_NAMESPACE}",
                    root.qname
                ),
            ));
        }
        let version = ctx.required(root, "version")?;
        if !(version.starts_with("1.") || version.starts_with("2.")) {
            return Err(ctx.err(root, format!("version \"{version}\" is not an SSP 1.x description")));
        }
        ctx.required(root, "name")?;

        let units = self.units(root)?;
        let mut systems = root.children_named("System");
        let system = systems.next().ok_or_else(|| ctx.err(root, "there is no ssd:System"))?;
        if let Some(second) = systems.next() {
            return Err(ctx.err(second, "a second ssd:System (the description holds exactly one)"));
        }
        let name = ctx.required(system, "name")?.to_string();

        let mut parsed: Vec<Parsed> = Vec::new();
        if let Some(elements) = system.child("Elements") {
            for element in &elements.children {
                match element.local.as_str() {
                    "Component" => {
                        let p = self.component(element)?;
                        if parsed.iter().any(|q| q.component.name == p.component.name) {
                            return Err(ctx.err(
                                element,
                                format!("a second element named '{}' in system '{name}'", p.component.name),
                            ));
                        }
                        parsed.push(p);
                    }
                    "System" => {
                        let sub = element.attr("name").unwrap_or("");
                        return Err(ctx.err(element, format!("nested system '{sub}' is not supported")));
                    }
                    "SignalDictionaryReference" => {
                        let sub = element.attr("name").unwrap_or("");
                        return Err(ctx.err(element, format!("signal dictionary reference '{sub}' is not supported")));
                    }
                    _ => {}
                }
            }
        }

        let connections = self.connections(system, &parsed, &units)?;

        // System-level bindings address components by hierarchical name and, being at a higher
        // level, take precedence: they come after the components' own values.
        if let Some(bindings) = system.child("ParameterBindings") {
            for binding in bindings.children_named("ParameterBinding") {
                let (prefix, set) = self.binding(binding, &format!("system '{name}'"))?;
                for p in set.parameters {
                    let full = format!("{prefix}{}", p.name);
                    let target = parsed
                        .iter_mut()
                        .filter(|c| full.starts_with(&format!("{}.", c.component.name)))
                        .max_by_key(|c| c.component.name.len());
                    let Some(target) = target else {
                        return Err(ctx.err(
                            binding,
                            format!(
                                "parameter '{full}' of set '{}' names no component of system '{name}'",
                                set.name
                            ),
                        ));
                    };
                    let variable = full[target.component.name.len() + 1..].to_string();
                    if variable.is_empty() {
                        return Err(ctx.err(binding, format!("parameter '{full}' names no variable")));
                    }
                    target.component.parameters.push((variable, p.value));
                }
            }
        }

        let mut settings = BTreeMap::new();
        self.settings(root, &mut settings)?;
        self.settings(system, &mut settings)?;
        let default_experiment = match root.child("DefaultExperiment") {
            Some(de) => {
                self.settings(de, &mut settings)?;
                let start = ctx.number(de, "startTime")?.unwrap_or(0.0);
                match ctx.number(de, "stopTime")? {
                    Some(stop) if stop < start => {
                        return Err(ctx.err(de, format!("stopTime {stop} is before startTime {start}")))
                    }
                    Some(stop) => Some(Experiment {
                        start_time: start,
                        stop_time: stop,
                    }),
                    None => None,
                }
            }
            None => None,
        };

        let connectors = parsed
            .iter()
            .flat_map(|p| p.connectors.iter().map(|k| Declared { component: p.component.name.clone(), connector: k.name.clone(), kind: k.kind.clone() }))
            .collect();
        Ok(System {
            name,
            components: parsed.into_iter().map(|p| p.component).collect(),
            connections,
            connectors,
            default_experiment,
            settings,
            unpacked: None,
        })
    }

    fn units(&self, root: &Node) -> Result<HashMap<String, UnitDef>, String> {
        let ctx = self.ctx;
        let mut units = HashMap::new();
        let Some(list) = root.child("Units") else {
            return Ok(units);
        };
        for unit in list.children_named("Unit") {
            let name = ctx.required(unit, "name")?;
            let base = unit
                .child("BaseUnit")
                .ok_or_else(|| ctx.err(unit, format!("unit '{name}' has no ssc:BaseUnit")))?;
            let mut exponents = [0; 8];
            for (e, key) in exponents.iter_mut().zip(BASE_UNITS) {
                *e = ctx.integer(base, key)?;
            }
            let factor = ctx.number(base, "factor")?.unwrap_or(1.0);
            if factor == 0.0 {
                return Err(ctx.err(base, format!("unit '{name}' has factor 0")));
            }
            let offset = ctx.number(base, "offset")?.unwrap_or(0.0);
            if units
                .insert(
                    name.to_string(),
                    UnitDef {
                        exponents,
                        factor,
                        offset,
                    },
                )
                .is_some()
            {
                return Err(ctx.err(unit, format!("unit '{name}' is defined twice")));
            }
        }
        Ok(units)
    }

    fn component(&self, node: &Node) -> Result<Parsed, String> {
        let ctx = self.ctx;
        let name = ctx.required(node, "name")?.to_string();
        if name.is_empty() {
            return Err(ctx.err(node, "a component with an empty name"));
        }
        let kind = node.attr("type").unwrap_or("application/x-fmu-sharedlibrary");
        if kind != "application/x-fmu-sharedlibrary" {
            return Err(ctx.err(
                node,
                format!("component '{name}' is of type {kind}; only FMUs are supported"),
            ));
        }
        match node.attr("implementation").unwrap_or("any") {
            "any" | "CoSimulation" => {}
            other => {
                return Err(ctx.err(
                    node,
                    format!("component '{name}' asks for implementation {other}; only CoSimulation"),
                ))
            }
        }
        let source = node.attr("source").ok_or_else(|| {
            ctx.err(
                node,
                format!("component '{name}' has no source (an FMU is needed to run it)"),
            )
        })?;
        let relative = uri_to_path(source).map_err(|e| ctx.err(node, format!("component '{name}': {e}")))?;
        let path = self.find_fmu(&relative).map_err(|looked| {
            let looked: Vec<String> = looked.iter().map(|p| p.display().to_string()).collect();
            ctx.err(
                node,
                format!(
                    "component '{name}': FMU '{source}' not found (looked at {})",
                    looked.join(", ")
                ),
            )
        })?;

        let mut connectors: Vec<Connector> = Vec::new();
        if let Some(list) = node.child("Connectors") {
            for c in list.children_named("Connector") {
                let connector = self.connector(c, &name)?;
                if connectors.iter().any(|k| k.name == connector.name) {
                    return Err(ctx.err(
                        c,
                        format!("component '{name}' declares connector '{}' twice", connector.name),
                    ));
                }
                connectors.push(connector);
            }
        }

        let mut parameters = Vec::new();
        if let Some(bindings) = node.child("ParameterBindings") {
            let self_prefix = format!("{name}.");
            for binding in bindings.children_named("ParameterBinding") {
                let (prefix, set) = self.binding(binding, &format!("component '{name}'"))?;
                for p in set.parameters {
                    let full = format!("{prefix}{}", p.name);
                    let variable = match full.strip_prefix(&self_prefix) {
                        Some(rest) if !prefix.is_empty() => rest.to_string(),
                        _ => full,
                    };
                    if variable.is_empty() {
                        return Err(ctx.err(binding, format!("parameter '{}' names no variable", p.name)));
                    }
                    parameters.push((variable, p.value));
                }
            }
        }
        Ok(Parsed {
            component: Component {
                name,
                source: path,
                parameters,
            },
            connectors,
        })
    }

    fn find_fmu(&self, relative: &Path) -> Result<PathBuf, Vec<PathBuf>> {
        let direct = self.base_dir.join(relative);
        if direct.is_file() {
            return Ok(direct);
        }
        let mut looked = vec![direct];
        if let Some(file) = relative.file_name() {
            for dir in self.fmu_search {
                let candidate = dir.join(file);
                if candidate.is_file() {
                    return Ok(candidate);
                }
                looked.push(candidate);
            }
        }
        Err(looked)
    }

    fn connector(&self, node: &Node, component: &str) -> Result<Connector, String> {
        let ctx = self.ctx;
        let name = ctx.required(node, "name")?.to_string();
        let kind = node
            .attr("kind")
            .ok_or_else(|| ctx.err(node, format!("connector '{name}' of '{component}' has no kind")))?
            .to_string();
        let flow = match kind.as_str() {
            "output" | "calculatedParameter" | "local" | "constant" => Flow::Out,
            "input" | "parameter" | "structuralParameter" => Flow::In,
            "inout" | "unspecified" => Flow::Either,
            other => {
                return Err(ctx.err(
                    node,
                    format!("connector '{name}' of '{component}' has unknown kind '{other}'"),
                ))
            }
        };
        let mut type_class = None;
        let mut unit = None;
        for child in &node.children {
            let class = match child.local.as_str() {
                "Real" | "Float64" | "Float32" => TypeClass::Real,
                "Integer" | "Int8" | "UInt8" | "Int16" | "UInt16" | "Int32" | "UInt32" | "Int64" | "UInt64"
                | "Enumeration" => TypeClass::Integer,
                "Boolean" => TypeClass::Boolean,
                "String" => TypeClass::String,
                "Binary" => TypeClass::Binary,
                "Clock" => TypeClass::Clock,
                "Dimension" => {
                    return Err(ctx.err(
                        child,
                        format!("connector '{name}' of '{component}' is an array; not supported"),
                    ))
                }
                _ => continue,
            };
            if type_class.is_some() {
                return Err(ctx.err(child, format!("connector '{name}' of '{component}' has two types")));
            }
            type_class = Some(class);
            if class == TypeClass::Real {
                unit = child.attr("unit").map(str::to_string);
            }
        }
        Ok(Connector {
            name,
            kind,
            flow,
            type_class,
            unit,
        })
    }

    /// One `ssd:ParameterBinding`: its prefix and the parameter set it brings.
    fn binding(&self, node: &Node, owner: &str) -> Result<(String, ParameterSet), String> {
        let ctx = self.ctx;
        let kind = node.attr("type").unwrap_or("application/x-ssp-parameter-set");
        if kind != "application/x-ssp-parameter-set" {
            return Err(ctx.err(
                node,
                format!("binding of {owner}: parameter sources of type {kind} are not supported"),
            ));
        }
        if node.attr("sourceBase").is_some_and(|b| b != "SSD") {
            return Err(ctx.err(
                node,
                format!("binding of {owner}: sourceBase=\"component\" is not supported"),
            ));
        }
        if node.child("ParameterMapping").is_some() {
            return Err(ctx.err(
                node,
                format!("binding of {owner}: ssd:ParameterMapping is not supported"),
            ));
        }
        let prefix = node.attr("prefix").unwrap_or("").to_string();
        let inline = node.child("ParameterValues");
        let set = match (node.attr("source"), inline) {
            (Some(_), Some(_)) => {
                return Err(ctx.err(
                    node,
                    format!("binding of {owner} has both a source and ssd:ParameterValues"),
                ))
            }
            (None, None) => {
                return Err(ctx.err(
                    node,
                    format!("binding of {owner} has neither a source nor ssd:ParameterValues"),
                ))
            }
            (Some(source), None) => {
                let relative = uri_to_path(source).map_err(|e| ctx.err(node, format!("binding of {owner}: {e}")))?;
                let direct = self.base_dir.join(&relative);
                let beside = relative.file_name().map(|f| self.base_dir.join(f));
                let path = match beside {
                    _ if direct.is_file() => direct,
                    Some(b) if b.is_file() => b,
                    _ => {
                        return Err(ctx.err(
                            node,
                            format!(
                                "binding of {owner}: parameter set '{source}' not found at {}",
                                direct.display()
                            ),
                        ))
                    }
                };
                ParameterSet::read(&path).map_err(|e| ctx.err(node, format!("binding of {owner}: {e}")))?
            }
            (None, Some(values)) => {
                let mut sets = values.children_named("ParameterSet");
                let set = sets
                    .next()
                    .ok_or_else(|| ctx.err(values, format!("binding of {owner}: no ssv:ParameterSet inside")))?;
                if sets.next().is_some() {
                    return Err(ctx.err(
                        values,
                        format!("binding of {owner}: more than one ssv:ParameterSet inside"),
                    ));
                }
                let text = ctx
                    .xml
                    .get(set.start..set.end)
                    .ok_or_else(|| ctx.err(set, "cannot locate the parameter set in the document"))?;
                ParameterSet::parse(text).map_err(|e| ctx.err(set, format!("binding of {owner}: {e}")))?
            }
        };
        Ok((prefix, set))
    }

    fn connections(
        &self,
        system: &Node,
        parsed: &[Parsed],
        units: &HashMap<String, UnitDef>,
    ) -> Result<Vec<Connection>, String> {
        let ctx = self.ctx;
        let mut out: Vec<Connection> = Vec::new();
        let mut into: HashMap<(String, String), usize> = HashMap::new();
        let Some(list) = system.child("Connections") else {
            return Ok(out);
        };
        for node in list.children_named("Connection") {
            let start_connector = ctx.required(node, "startConnector")?;
            let end_connector = ctx.required(node, "endConnector")?;
            let (start_element, end_element) = match (node.attr("startElement"), node.attr("endElement")) {
                (Some(s), Some(e)) => (s, e),
                (s, e) => {
                    let shown = |el: Option<&str>, c: &str| {
                        el.map_or(format!("system connector '{c}'"), |el| format!("'{el}.{c}'"))
                    };
                    return Err(ctx.err(
                        node,
                        format!(
                            "connection {} → {}: connections to the system's own connectors are not supported",
                            shown(s, start_connector),
                            shown(e, end_connector)
                        ),
                    ));
                }
            };
            let what = format!("connection '{start_element}.{start_connector}' → '{end_element}.{end_connector}'");
            for key in ["startIndices", "endIndices"] {
                if node.attr(key).is_some() {
                    return Err(ctx.err(node, format!("{what}: {key} (array connections) are not supported")));
                }
            }
            let find = |element: &str, connector: &str, side: &str| -> Result<&Connector, String> {
                let component = parsed.iter().find(|p| p.component.name == element).ok_or_else(|| {
                    ctx.err(
                        node,
                        format!("{what}: there is no component '{element}' ({side}Element)"),
                    )
                })?;
                component
                    .connectors
                    .iter()
                    .find(|c| c.name == connector)
                    .ok_or_else(|| {
                        ctx.err(
                            node,
                            format!("{what}: component '{element}' has no connector '{connector}' ({side}Connector)"),
                        )
                    })
            };
            let start = find(start_element, start_connector, "start")?;
            let end = find(end_element, end_connector, "end")?;
            let forward = match (start.flow, end.flow) {
                (Flow::Out, Flow::In)
                | (Flow::Out, Flow::Either)
                | (Flow::Either, Flow::In)
                | (Flow::Either, Flow::Either) => true,
                (Flow::In, Flow::Out) | (Flow::In, Flow::Either) | (Flow::Either, Flow::Out) => false,
                (Flow::Out, Flow::Out) | (Flow::In, Flow::In) => {
                    return Err(ctx.err(
                        node,
                        format!(
                            "{what}: the start is of kind {} and the end of kind {}; one end must feed the other",
                            start.kind, end.kind
                        ),
                    ))
                }
            };
            let ((from_c, from), (to_c, to)) = if forward {
                ((start_element, start), (end_element, end))
            } else {
                ((end_element, end), (start_element, start))
            };
            if let (Some(a), Some(b)) = (from.type_class, to.type_class) {
                if a != b {
                    return Err(ctx.err(node, format!("{what} joins a {a:?} connector to a {b:?} connector")));
                }
            }

            let mut factor = 1.0;
            let mut offset = 0.0;
            let suppress = ctx.boolean(node, "suppressUnitConversion")?;
            if !suppress {
                if let (Some(ua), Some(ub)) = (&from.unit, &to.unit) {
                    if ua != ub {
                        let def = |u: &str| {
                            units
                                .get(u)
                                .ok_or_else(|| ctx.err(node, format!("{what}: unit '{u}' is not defined in ssd:Units")))
                        };
                        let (a, b) = (def(ua)?, def(ub)?);
                        if a.exponents != b.exponents {
                            return Err(ctx.err(node, format!("{what}: unit '{ua}' cannot be converted to '{ub}'")));
                        }
                        // SI = fa·x + oa = fb·y + ob
                        factor = a.factor / b.factor;
                        offset = (a.offset - b.offset) / b.factor;
                    }
                }
            }
            for t in &node.children {
                match t.local.as_str() {
                    "LinearTransformation" => {
                        let f = ctx.number(t, "factor")?.unwrap_or(1.0);
                        let o = ctx.number(t, "offset")?.unwrap_or(0.0);
                        // applied to the value already converted to the target unit
                        factor *= f;
                        offset = f * offset + o;
                    }
                    "BooleanMappingTransformation"
                    | "IntegerMappingTransformation"
                    | "EnumerationMappingTransformation" => {
                        return Err(ctx.err(t, format!("{what}: {} is not supported", t.local)))
                    }
                    _ => continue,
                }
            }
            let transformed = factor != 1.0 || offset != 0.0;
            if transformed
                && [from.type_class, to.type_class]
                    .iter()
                    .any(|c| c.is_some_and(|c| c != TypeClass::Real))
            {
                return Err(ctx.err(
                    node,
                    format!("{what}: a linear transformation or unit conversion needs Real connectors"),
                ));
            }

            let key = (to_c.to_string(), to.name.clone());
            if let Some(&i) = into.get(&key) {
                let first: &Connection = &out[i];
                return Err(ctx.err(
                    node,
                    format!(
                        "input '{to_c}.{}' is fed twice: from '{}.{}' and from '{from_c}.{}'",
                        to.name, first.from_component, first.from_connector, from.name
                    ),
                ));
            }
            into.insert(key, out.len());
            out.push(Connection {
                from_component: from_c.to_string(),
                from_connector: from.name.clone(),
                to_component: to_c.to_string(),
                to_connector: to.name.clone(),
                factor,
                offset,
            });
        }
        Ok(out)
    }

    /// The master's settings from an element's `Annotations`.
    fn settings(&self, owner: &Node, settings: &mut BTreeMap<String, String>) -> Result<(), String> {
        let ctx = self.ctx;
        let Some(annotations) = owner.child("Annotations") else {
            return Ok(());
        };
        for annotation in annotations.children_named("Annotation") {
            if ctx.required(annotation, "type")? != MASTER_ANNOTATION {
                continue;
            }
            let element = match annotation.children.as_slice() {
                [one] => one,
                [] => {
                    return Err(ctx.err(
                        annotation,
                        format!("the {MASTER_ANNOTATION} annotation holds no element"),
                    ))
                }
                [_, second, ..] => {
                    return Err(ctx.err(
                        second,
                        format!("the {MASTER_ANNOTATION} annotation holds more than one element"),
                    ))
                }
            };
            for (key, value) in &element.attrs {
                if settings.insert(key.clone(), value.clone()).is_some() {
                    return Err(ctx.err(element, format!("master setting '{key}' is given twice")));
                }
            }
        }
        Ok(())
    }
}

/// A relative URI reference (or a `file:` URI) as a path; other schemes and fragments are refused.
fn uri_to_path(uri: &str) -> Result<PathBuf, String> {
    if uri.is_empty() {
        return Err("an empty source".into());
    }
    if uri.contains('#') {
        return Err(format!("'{uri}': fragment references are not supported"));
    }
    if uri.get(..5).is_some_and(|s| s.eq_ignore_ascii_case("file:")) {
        // RFC 8089, as fmuResourceLocation is read (drive letters, UNC shares, escapes).
        let path = resource_uri::parse(uri, PathStyle::NATIVE).map_err(|why| format!("'{uri}': {why}"))?;
        return Ok(PathBuf::from(path));
    }
    if let Some(colon) = uri.find(':') {
        let scheme = &uri[..colon];
        let looks_like_scheme = scheme.len() > 1
            && scheme.starts_with(|c: char| c.is_ascii_alphabetic())
            && scheme.chars().all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c));
        if looks_like_scheme {
            return Err(format!(
                "'{uri}': URI scheme '{scheme}' is not supported (use a relative reference)"
            ));
        }
    }
    let path = percent_decode(uri).map_err(|e| format!("'{uri}': {e}"))?;
    Ok(PathBuf::from(path.strip_prefix("./").unwrap_or(&path)))
}

fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match (
            bytes[i],
            bytes.get(i + 1).copied().and_then(hex),
            bytes.get(i + 2).copied().and_then(hex),
        ) {
            (b'%', Some(h), Some(l)) => {
                out.push((h * 16 + l) as u8);
                i += 3;
            }
            (b, _, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8(out).map_err(|_| "percent-encoding that is not UTF-8".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_sources_are_read_as_rfc_8089_says() {
        assert_eq!(uri_to_path("file:///tmp/a%20b/x.fmu"), Ok(PathBuf::from("/tmp/a b/x.fmu")));
        assert_eq!(uri_to_path("file://localhost/tmp/x.fmu"), Ok(PathBuf::from("/tmp/x.fmu")));
        assert_eq!(uri_to_path("FILE:/tmp/x.fmu"), Ok(PathBuf::from("/tmp/x.fmu")));
        // A host other than this machine is no path here (it was read as the folder 'server').
        let e = uri_to_path("file://server/share/x.fmu").unwrap_err();
        assert!(e.contains("file://server/share/x.fmu") && e.contains("server"), "{e}");
        assert_eq!(uri_to_path("resources/x.fmu"), Ok(PathBuf::from("resources/x.fmu")));
    }

    use crate::master::ssv::ParameterValue;
    use std::io::Write;

    /// A scratch directory removed at the end of the test.
    struct Scratch(PathBuf);

    impl Scratch {
        fn new(name: &str) -> Scratch {
            let dir = std::env::temp_dir().join(format!("tribodyn-ssp-test-{name}-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).unwrap();
            Scratch(dir)
        }

        fn file(&self, relative: &str, content: &str) -> PathBuf {
            let path = self.0.join(relative);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, content).unwrap();
            path
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    const SSV: &str = r#"<?xml version="1.0"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="e6">
  <ssv:Parameters>
    <ssv:Parameter name="bore"><ssv:Real value="0.0762"/></ssv:Parameter>
    <ssv:Parameter name="speed_mode"><ssv:Integer value="1"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#;

    /// Two components (crank: resources/CrankTrain.fmu beside the SSD; bearing:
    /// JournalBearing.fmu only in the search directory), three connections, an inline and a
    /// .ssv binding, a system-level binding, units, the default experiment and the master
    /// annotation.
    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="e6_engine">
  <ssd:System name="engine">
    <ssd:Elements>
      <ssd:Component name="crank" type="application/x-fmu-sharedlibrary" source="resources/CrankTrain.fmu">
        <ssd:Connectors>
          <ssd:Connector name="journal1_x" kind="output"><ssc:Real unit="mm"/></ssd:Connector>
          <ssd:Connector name="crank_speed" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="bearing1_force_x" kind="input"><ssc:Real unit="N"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="params/e6.ssv" prefix="crank."/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="bearing" source="JournalBearing.fmu">
        <ssd:Connectors>
          <ssd:Connector name="journal_x" kind="input"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="journal_speed" kind="input"/>
          <ssd:Connector name="force_x" kind="output"><ssc:Real unit="N"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="main_bearing">
                <ssv:Parameters>
                  <ssv:Parameter name="radius"><ssv:Real value="0.025"/></ssv:Parameter>
                  <ssv:Parameter name="model"><ssv:Integer value="1"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="crank" startConnector="journal1_x" endElement="bearing" endConnector="journal_x"/>
      <ssd:Connection startElement="crank" startConnector="bearing1_force_x" endElement="bearing" endConnector="force_x">
        <ssc:LinearTransformation factor="-1" offset="0"/>
      </ssd:Connection>
      <ssd:Connection startElement="crank" startConnector="crank_speed" endElement="bearing" endConnector="journal_speed"/>
    </ssd:Connections>
    <ssd:ParameterBindings>
      <ssd:ParameterBinding prefix="bearing.">
        <ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="override">
            <ssv:Parameters>
              <ssv:Parameter name="length"><ssv:Real value="0.02"/></ssv:Parameter>
            </ssv:Parameters>
          </ssv:ParameterSet>
        </ssd:ParameterValues>
      </ssd:ParameterBinding>
    </ssd:ParameterBindings>
  </ssd:System>
  <ssd:Units>
    <ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>
    <ssc:Unit name="mm"><ssc:BaseUnit m="1" factor="0.001"/></ssc:Unit>
    <ssc:Unit name="N"><ssc:BaseUnit kg="1" m="1" s="-2"/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0" stopTime="0.2"/>
  <ssd:Annotations>
    <ssc:Annotation type="com.example.other"><x:Ignored xmlns:x="urn:x" step="1"/></ssc:Annotation>
    <ssc:Annotation type="org.tribodyn.master">
      <tb:Master xmlns:tb="urn:tribodyn" algorithm="gauss-seidel" step="1e-4" tb:extrapolation="linear"/>
    </ssc:Annotation>
  </ssd:Annotations>
</ssd:SystemStructureDescription>"#;

    /// The SSD's directory with resources/CrankTrain.fmu and params/e6.ssv, and a separate
    /// search directory with JournalBearing.fmu (empty dummies: the reader only checks them).
    fn layout(name: &str) -> (Scratch, PathBuf, Vec<PathBuf>) {
        let s = Scratch::new(name);
        s.file("ssd/resources/CrankTrain.fmu", "");
        s.file("ssd/params/e6.ssv", SSV);
        s.file("fmus/JournalBearing.fmu", "");
        let (base, search) = (s.0.join("ssd"), vec![s.0.join("fmus")]);
        (s, base, search)
    }

    fn parse_err(name: &str, xml: &str) -> String {
        let (_s, base, search) = layout(name);
        match System::parse_ssd(xml, &base, &search) {
            Ok(system) => panic!("expected an error, got {system:?}"),
            Err(e) => e,
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * (1.0 + b.abs())
    }

    #[test]
    fn reads_components_connections_parameters_experiment_and_settings() {
        let (s, base, search) = layout("full");
        let system = System::parse_ssd(SSD, &base, &search).unwrap();
        assert_eq!(system.name, "engine");
        assert_eq!(system.components.len(), 2);
        let crank = &system.components[0];
        assert_eq!(crank.name, "crank");
        assert_eq!(crank.source, base.join("resources/CrankTrain.fmu"));
        assert_eq!(
            crank.parameters,
            vec![
                ("bore".to_string(), ParameterValue::Real(0.0762)),
                ("speed_mode".to_string(), ParameterValue::Integer(1))
            ]
        );
        let bearing = &system.components[1];
        assert_eq!(bearing.source, s.0.join("fmus/JournalBearing.fmu"));
        assert_eq!(
            bearing.parameters,
            vec![
                ("radius".to_string(), ParameterValue::Real(0.025)),
                ("model".to_string(), ParameterValue::Integer(1)),
                ("length".to_string(), ParameterValue::Real(0.02)),
            ]
        );

        assert_eq!(system.connections.len(), 3);
        let c = &system.connections[0];
        assert_eq!(
            (
                c.from_component.as_str(),
                c.from_connector.as_str(),
                c.to_component.as_str(),
                c.to_connector.as_str()
            ),
            ("crank", "journal1_x", "bearing", "journal_x")
        );
        assert!(close(c.factor, 0.001) && c.offset == 0.0, "mm → m: {c:?}");
        // written input-first: the data still flows from the output
        let c = &system.connections[1];
        assert_eq!(
            (
                c.from_component.as_str(),
                c.from_connector.as_str(),
                c.to_component.as_str(),
                c.to_connector.as_str()
            ),
            ("bearing", "force_x", "crank", "bearing1_force_x")
        );
        assert_eq!((c.factor, c.offset), (-1.0, 0.0));
        let c = &system.connections[2];
        assert_eq!(
            (c.to_connector.as_str(), c.factor, c.offset),
            ("journal_speed", 1.0, 0.0)
        );

        assert_eq!(
            system.default_experiment,
            Some(Experiment {
                start_time: 0.0,
                stop_time: 0.2
            })
        );
        let settings: Vec<(&str, &str)> = system.settings.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
        assert_eq!(
            settings,
            vec![
                ("algorithm", "gauss-seidel"),
                ("extrapolation", "linear"),
                ("step", "1e-4")
            ]
        );
        assert_eq!(system.unpacked, None);
    }

    #[test]
    fn reads_an_ssd_file_and_an_ssp_archive() {
        let (s, base, _) = layout("files");
        let local = SSD.replace(
            r#"source="JournalBearing.fmu""#,
            r#"source="resources/JournalBearing.fmu""#,
        );
        s.file("ssd/resources/JournalBearing.fmu", "");
        let ssd = s.file("ssd/engine.ssd", &local);
        let system = System::read(&ssd).unwrap();
        assert_eq!(system.components[1].source, base.join("resources/JournalBearing.fmu"));
        assert_eq!(system.components[0].parameters.len(), 2);

        let ssp = s.0.join("engine.ssp");
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&ssp).unwrap());
        let options = zip::write::SimpleFileOptions::default();
        let archived = local.replace("params/e6.ssv", "resources/e6.ssv");
        for (name, content) in [
            (SSP_ROOT_SSD, archived.as_str()),
            ("resources/CrankTrain.fmu", ""),
            ("resources/JournalBearing.fmu", ""),
            ("resources/e6.ssv", SSV),
        ] {
            zip.start_file(name, options).unwrap();
            zip.write_all(content.as_bytes()).unwrap();
        }
        zip.finish().unwrap();
        let system = System::read(&ssp).unwrap();
        let dir = system.unpacked.clone().expect("unpacked directory");
        assert!(system
            .components
            .iter()
            .all(|c| c.source.starts_with(&dir) && c.source.is_file()));
        assert_eq!(
            system.components[0].parameters[0],
            ("bore".to_string(), ParameterValue::Real(0.0762))
        );
        assert_eq!(system.connections.len(), 3);
        drop(system);
        assert!(!dir.exists(), "the unpacked archive is removed with the system");

        std::fs::write(&ssp, b"PK\x03\x04 not really").unwrap();
        assert!(System::read(&ssp).unwrap_err().contains("engine.ssp"));
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&ssp).unwrap());
        zip.start_file("Other.ssd", options).unwrap();
        zip.write_all(local.as_bytes()).unwrap();
        zip.finish().unwrap();
        assert!(System::read(&ssp).unwrap_err().contains(SSP_ROOT_SSD));
    }

    #[test]
    fn unit_conversion_with_offset_folds_before_the_linear_transformation() {
        let xml = SSD
            .replace(r#"<ssc:Real unit="mm"/>"#, r#"<ssc:Real unit="degC"/>"#)
            .replace(r#"<ssc:Real unit="m"/>"#, r#"<ssc:Real unit="K"/>"#)
            .replace(
                r#"<ssc:Unit name="m">"#,
                r#"<ssc:Unit name="K"><ssc:BaseUnit K="1"/></ssc:Unit>
    <ssc:Unit name="degC"><ssc:BaseUnit K="1" offset="273.15"/></ssc:Unit>
    <ssc:Unit name="m">"#,
            )
            .replace(
                r#"endConnector="journal_x"/>"#,
                r#"endConnector="journal_x"><ssc:LinearTransformation factor="2" offset="1"/></ssd:Connection>"#,
            );
        let (_s, base, search) = layout("offset");
        let c = System::parse_ssd(&xml, &base, &search).unwrap().connections.remove(0);
        // y = 2 · (x + 273.15) + 1
        assert!(close(c.factor, 2.0) && close(c.offset, 547.3), "{c:?}");

        let suppressed = xml.replace(
            r#"endConnector="journal_x">"#,
            r#"endConnector="journal_x" suppressUnitConversion="true">"#,
        );
        let c = System::parse_ssd(&suppressed, &base, &search)
            .unwrap()
            .connections
            .remove(0);
        assert_eq!((c.factor, c.offset), (2.0, 1.0));

        let incompatible = SSD.replace(r#"<ssc:Real unit="m"/>"#, r#"<ssc:Real unit="N"/>"#);
        let e = System::parse_ssd(&incompatible, &base, &search).unwrap_err();
        assert!(e.contains("'mm' cannot be converted to 'N'"), "{e}");
        let undefined = SSD.replace(r#"<ssc:Real unit="m"/>"#, r#"<ssc:Real unit="furlong"/>"#);
        assert!(System::parse_ssd(&undefined, &base, &search)
            .unwrap_err()
            .contains("'furlong'"));
    }

    #[test]
    fn prefix_on_a_component_binding_is_prepended_to_the_names() {
        let xml = SSD.replace(r#"prefix="crank.""#, r#"prefix="cyl1.""#);
        let (_s, base, search) = layout("prefix");
        let system = System::parse_ssd(&xml, &base, &search).unwrap();
        assert_eq!(system.components[0].parameters[0].0, "cyl1.bore");
        let xml = SSD.replace(r#"prefix="bearing.""#, r#"prefix="liner.""#);
        let e = System::parse_ssd(&xml, &base, &search).unwrap_err();
        assert!(e.contains("'liner.length'") && e.contains("names no component"), "{e}");
    }

    #[test]
    fn bad_xml_is_an_error_naming_the_file_and_the_tag() {
        let e = parse_err("badxml", &SSD.replace("</ssd:Elements>", "</ssd:Element>"));
        assert!(e.contains("not well-formed XML") && e.contains("ssd:Element"), "{e}");
        assert!(e.contains("SSD in"), "{e}");
        let e = parse_err("badxml2", "just text");
        assert!(e.contains("no element"), "{e}");
        let e = parse_err("badxml3", &SSD.replace("</ssd:SystemStructureDescription>", ""));
        assert!(
            e.contains("ssd:SystemStructureDescription") && e.contains("never closed"),
            "{e}"
        );
        let (s, _, _) = layout("badxml4");
        let path = s.file("broken.ssd", "<ssd:SystemStructureDescription>");
        let e = System::read(&path).unwrap_err();
        assert!(e.contains("broken.ssd"), "{e}");
    }

    #[test]
    fn wrong_root_element_is_an_error() {
        let e = parse_err("root", r#"<fmiModelDescription fmiVersion="2.0"/>"#);
        assert!(
            e.contains("fmiModelDescription") && e.contains("SystemStructureDescription"),
            "{e}"
        );
        let wrong_ns = SSD.replace(
            "http://ssp-standard.org/SSP1/SystemStructureDescription",
            "urn:elsewhere",
        );
        assert!(parse_err("root2", &wrong_ns).contains("urn:elsewhere"));
        let e = parse_err(
            "root3",
            &SSD.replace(r#"version="1.0" name="e6_engine""#, r#"name="e6_engine""#),
        );
        assert!(e.contains("'version'"), "{e}");
    }

    #[test]
    fn connection_to_an_unknown_component_is_an_error() {
        let e = parse_err(
            "unknown_component",
            &SSD.replace(
                r#"endElement="bearing" endConnector="journal_x""#,
                r#"endElement="pump" endConnector="journal_x""#,
            ),
        );
        assert!(e.contains("no component 'pump'") && e.contains("ssd:Connection"), "{e}");
        assert!(e.contains("line "), "{e}");
    }

    #[test]
    fn connection_to_an_unknown_connector_is_an_error() {
        let e = parse_err(
            "unknown_connector",
            &SSD.replace(r#"endConnector="journal_x""#, r#"endConnector="journal_z""#),
        );
        assert!(e.contains("'bearing' has no connector 'journal_z'"), "{e}");
    }

    #[test]
    fn missing_fmu_is_an_error_naming_component_and_file() {
        let e = parse_err(
            "missing_fmu",
            &SSD.replace("resources/CrankTrain.fmu", "resources/Liner.fmu"),
        );
        assert!(
            e.contains("component 'crank'") && e.contains("Liner.fmu") && e.contains("not found"),
            "{e}"
        );
        let e = parse_err("no_source", &SSD.replace(r#" source="JournalBearing.fmu""#, ""));
        assert!(e.contains("'bearing' has no source"), "{e}");
    }

    #[test]
    fn duplicate_component_name_is_an_error() {
        let e = parse_err(
            "duplicate",
            &SSD.replace(r#"<ssd:Component name="bearing""#, r#"<ssd:Component name="crank""#),
        );
        assert!(e.contains("second element named 'crank'"), "{e}");
    }

    #[test]
    fn two_connections_into_one_input_are_an_error() {
        let e = parse_err(
            "two_into_one",
            &SSD.replace(r#"endConnector="journal_speed""#, r#"endConnector="journal_x""#),
        );
        assert!(
            e.contains("'bearing.journal_x' is fed twice") && e.contains("'crank.crank_speed'"),
            "{e}"
        );
    }

    #[test]
    fn missing_ssv_is_an_error_naming_it() {
        let e = parse_err("missing_ssv", &SSD.replace("params/e6.ssv", "params/missing.ssv"));
        assert!(e.contains("missing.ssv") && e.contains("component 'crank'"), "{e}");
        let (s, base, search) = layout("bad_ssv");
        s.file("ssd/params/e6.ssv", &SSV.replace("0.0762", "wide"));
        let e = System::parse_ssd(SSD, &base, &search).unwrap_err();
        assert!(e.contains("e6.ssv") && e.contains("'bore'"), "{e}");
        let e = parse_err("bad_inline", &SSD.replace(r#"value="0.025""#, r#"value="x""#));
        assert!(e.contains("'radius'") && e.contains("component 'bearing'"), "{e}");
    }

    #[test]
    fn unsupported_and_malformed_parts_are_rejected() {
        let e = parse_err(
            "system_connector",
            &SSD.replace(
                r#"startElement="crank" startConnector="crank_speed""#,
                r#"startConnector="speed""#,
            ),
        );
        assert!(
            e.contains("system connector 'speed'") && e.contains("not supported"),
            "{e}"
        );
        let nested = SSD.replace("</ssd:Elements>", r#"<ssd:System name="cylinder2"/></ssd:Elements>"#);
        assert!(parse_err("nested", &nested).contains("nested system 'cylinder2'"));
        let e = parse_err(
            "no_kind",
            &SSD.replace(r#"name="crank_speed" kind="output""#, r#"name="crank_speed""#),
        );
        assert!(e.contains("'crank_speed'") && e.contains("no kind"), "{e}");
        let e = parse_err(
            "two_outputs",
            &SSD.replace(
                r#"name="journal_speed" kind="input""#,
                r#"name="journal_speed" kind="output""#,
            ),
        );
        assert!(
            e.contains("'bearing.journal_speed'") && e.contains("kind output and the end of kind output"),
            "{e}"
        );
        let e = parse_err("bad_factor", &SSD.replace(r#"factor="-1""#, r#"factor="minus one""#));
        assert!(e.contains("minus one") && e.contains("ssc:LinearTransformation"), "{e}");
        let e = parse_err(
            "scheme",
            &SSD.replace("JournalBearing.fmu", "https://example.com/JournalBearing.fmu"),
        );
        assert!(e.contains("'https'") && e.contains("'bearing'"), "{e}");
        let e = parse_err(
            "twice",
            &SSD.replace(r#"step="1e-4""#, r#"step="1e-4" x:step="2" xmlns:x="urn:x""#),
        );
        assert!(e.contains("'step' is given twice"), "{e}");
        let e = parse_err(
            "experiment",
            &SSD.replace(r#"startTime="0" stopTime="0.2""#, r#"startTime="1" stopTime="0.2""#),
        );
        assert!(e.contains("stopTime") && e.contains("ssd:DefaultExperiment"), "{e}");
        let xml = SSD.replace(r#"startTime="0" stopTime="0.2""#, r#"startTime="0.1""#);
        let (_s, base, search) = layout("no_stop");
        assert_eq!(
            System::parse_ssd(&xml, &base, &search).unwrap().default_experiment,
            None
        );
    }
}
