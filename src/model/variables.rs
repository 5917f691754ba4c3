//! The ONE variable table of RailWear.
//!
//! Every FMI variable is one [`Variable`] row in [`table`]: its name (structured naming, e.g.
//! `curve.radius`, later `wheel[1].normal_load`), value reference, type, causality, variability,
//! initial, unit, display unit, description, accepted range and the getter/setter on [`Model`].
//! The row drives get/set dispatch in `fmi2`, the start values (taken from the getter on a model
//! with default parameters, so the XML and the binary cannot disagree), the units and the XML.
//!
//! Value references, unique per base type:
//! - Real 1-99: parameters; 100-199: route and vehicle outputs;
//!   1000 + 100 (k - 1) + j: output j of wheel k = 1..4; 2000 + 100 (i - 1) + j: wheelset i = 1..2.
//! - String 1-99: parameters.
//!
//! When a physics part lands, add its rows here (per-wheel rows with [`per_index`]).

use super::Model;
use std::collections::HashMap;

/// FMI 2.0 base type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    /// The XML element name of the type.
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// A value of one of the four base types.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The base type of the value.
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }

    /// The value as XML attribute text (doubles in shortest round-trip form: 17 digits at most).
    pub fn xml_text(&self) -> String {
        match self {
            Value::Real(x) => format_real(*x),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => b.to_string(),
            Value::String(s) => s.clone(),
        }
    }
}

/// Shortest text that parses back to the same double (Rust's float formatting round-trips).
pub fn format_real(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-4..1e15).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 initial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Causality {
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

impl Variability {
    pub fn xml_name(self) -> &'static str {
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
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// Reads a variable from the model; the `usize` is [`Variable::index`] (wheel or wheelset index).
pub type Getter = fn(&Model, usize) -> Value;
/// Writes an already type- and range-checked value into the model.
pub type Setter = fn(&mut Model, usize, &Value);

/// One row of the variable table.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` means the XML leaves the attribute out (the standard's default applies).
    pub initial: Option<Initial>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: String,
    /// Accepted range of a Real (inclusive), also written to the XML.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Strings: refuse the empty string.
    pub non_empty: bool,
    /// Index passed to the getter/setter (1-based wheel or wheelset number; 0 for scalars).
    pub index: usize,
    pub get: Getter,
    pub set: Option<Setter>,
}

impl Variable {
    /// Whether the XML carries a start value: parameters, inputs, and initial exact/approx.
    pub fn has_start(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
            || matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx))
            || self.variability == Variability::Constant
    }

    /// The start value: what the getter reports on a model with default parameters.
    pub fn start(&self) -> Option<Value> {
        if self.has_start() {
            Some((self.get)(&Model::new(super::Params::default()), self.index))
        } else {
            None
        }
    }

    /// Effective initial (the standard's default when the attribute is left out).
    pub fn effective_initial(&self) -> Option<Initial> {
        if let Some(i) = self.initial {
            return Some(i);
        }
        match (self.causality, self.variability) {
            (Causality::Input, _) => None,
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter, _) => Some(Initial::Calculated),
            (_, Variability::Constant) => Some(Initial::Exact),
            _ => Some(Initial::Calculated),
        }
    }

    /// Checks a value against the type, the finiteness and the range of this variable.
    pub fn check(&self, value: &Value) -> Result<(), Refusal> {
        if value.var_type() != self.ty {
            return Err(Refusal::Invalid(format!("expects a {} value", self.ty.xml_name())));
        }
        match value {
            Value::Real(x) => {
                if !x.is_finite() {
                    return Err(Refusal::Invalid(format!("value {x} is not finite")));
                }
                let lo = self.min.unwrap_or(f64::NEG_INFINITY);
                let hi = self.max.unwrap_or(f64::INFINITY);
                if *x < lo || *x > hi {
                    let u = self.unit.unwrap_or("");
                    return Err(Refusal::OutOfRange(format!(
                        "value {} {u} outside the accepted range [{}, {}] {u}",
                        format_real(*x),
                        format_real(lo),
                        format_real(hi)
                    )));
                }
            }
            Value::Integer(i) => {
                let x = *i as f64;
                if self.min.is_some_and(|lo| x < lo) || self.max.is_some_and(|hi| x > hi) {
                    return Err(Refusal::OutOfRange(format!(
                        "value {i} outside the accepted range [{}, {}]",
                        format_real(self.min.unwrap_or(f64::NEG_INFINITY)),
                        format_real(self.max.unwrap_or(f64::INFINITY))
                    )));
                }
            }
            Value::String(s) if self.non_empty && s.trim().is_empty() => {
                return Err(Refusal::Invalid("the string must not be empty".to_string()));
            }
            _ => {}
        }
        Ok(())
    }

    /// Checks and writes a value; on a refusal the model is unchanged.
    pub fn set_value(&self, model: &mut Model, value: &Value) -> Result<(), Refusal> {
        let set = self.set.ok_or_else(|| {
            Refusal::Invalid(format!("variable '{}' (vr {}) cannot be set", self.name, self.vr))
        })?;
        self.check(value)
            .map_err(|e| e.map(|m| format!("variable '{}' (vr {}): {m}", self.name, self.vr)))?;
        set(model, self.index, value);
        Ok(())
    }
}

/// Why [`Variable::check`] or [`Variable::set_value`] refused a value; Display gives the message.
#[derive(Clone, Debug, PartialEq)]
pub enum Refusal {
    /// Outside the variable's [min, max]: the message names the accepted range.
    OutOfRange(String),
    /// The wrong type, not finite, an empty string, or a variable that cannot be set.
    Invalid(String),
}

impl Refusal {
    /// The same refusal with its message rewritten by `f`.
    pub fn map(self, f: impl FnOnce(String) -> String) -> Refusal {
        match self {
            Refusal::OutOfRange(m) => Refusal::OutOfRange(f(m)),
            Refusal::Invalid(m) => Refusal::Invalid(f(m)),
        }
    }
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Refusal::OutOfRange(m) | Refusal::Invalid(m) => write!(f, "{m}"),
        }
    }
}

/// A unit with optional base-unit exponents and display units (name, factor).
#[derive(Clone, Copy, Debug)]
pub struct UnitDef {
    pub name: &'static str,
    /// SI base-unit exponents, in the order kg, m, s, A, K, mol, cd, rad.
    pub base: [i32; 8],
    pub display: &'static [(&'static str, f64)],
}

/// Every unit the FMU declares, with the display units users see.
pub const UNITS: &[UnitDef] = &[
    UnitDef { name: "m", base: [0, 1, 0, 0, 0, 0, 0, 0], display: &[("mm", 1000.0)] },
    UnitDef { name: "m/s", base: [0, 1, -1, 0, 0, 0, 0, 0], display: &[("km/h", 3.6)] },
    UnitDef { name: "s", base: [0, 0, 1, 0, 0, 0, 0, 0], display: &[] },
    UnitDef { name: "N", base: [1, 1, -2, 0, 0, 0, 0, 0], display: &[("kN", 1e-3)] },
    UnitDef { name: "N.m", base: [1, 2, -2, 0, 0, 0, 0, 0], display: &[("kN.m", 1e-3)] },
    UnitDef { name: "Pa", base: [1, -1, -2, 0, 0, 0, 0, 0], display: &[("MPa", 1e-6)] },
    UnitDef { name: "m2", base: [0, 2, 0, 0, 0, 0, 0, 0], display: &[("mm2", 1e6)] },
    UnitDef { name: "m3/m", base: [0, 2, 0, 0, 0, 0, 0, 0], display: &[("mm3/mm", 1e6)] },
    UnitDef { name: "m3", base: [0, 3, 0, 0, 0, 0, 0, 0], display: &[("mm3", 1e9)] },
    UnitDef { name: "1/m", base: [0, -1, 0, 0, 0, 0, 0, 0], display: &[] },
    UnitDef { name: "rad", base: [0, 0, 0, 0, 0, 0, 0, 1], display: &[("deg", 57.29577951308232)] },
    UnitDef { name: "s/m", base: [0, -1, 1, 0, 0, 0, 0, 0], display: &[] },
    UnitDef { name: "kg/J", base: [0, -2, 2, 0, 0, 0, 0, 0], display: &[] },
    UnitDef { name: "1", base: [0, 0, 0, 0, 0, 0, 0, 0], display: &[] },
];

/// A Real parameter row.
#[allow(clippy::too_many_arguments)]
fn real_param(
    name: &str,
    vr: u32,
    variability: Variability,
    unit: &'static str,
    display_unit: Option<&'static str>,
    range: (f64, f64),
    description: &str,
    gs: (Getter, Setter),
) -> Variable {
    Variable {
        name: name.to_string(),
        vr,
        ty: VarType::Real,
        causality: Causality::Parameter,
        variability,
        initial: None,
        unit: Some(unit),
        display_unit,
        description: description.to_string(),
        min: Some(range.0),
        max: Some(range.1),
        non_empty: false,
        index: 0,
        get: gs.0,
        set: Some(gs.1),
    }
}

/// A String parameter row (fixed, non-empty).
fn string_param(name: &str, vr: u32, description: &str, gs: (Getter, Setter)) -> Variable {
    typed_param(name, vr, VarType::String, None, description, gs)
}

/// A fixed Integer, Boolean or String parameter row; `range` for Integers (inclusive); Strings
/// are non-empty.
fn typed_param(
    name: &str,
    vr: u32,
    ty: VarType,
    range: Option<(i32, i32)>,
    description: &str,
    gs: (Getter, Setter),
) -> Variable {
    Variable {
        name: name.to_string(),
        vr,
        ty,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        unit: None,
        display_unit: None,
        description: description.to_string(),
        min: range.map(|r| r.0 as f64),
        max: range.map(|r| r.1 as f64),
        non_empty: ty == VarType::String,
        index: 0,
        get: gs.0,
        set: Some(gs.1),
    }
}

/// A continuous Real output row, computed by the model (initial calculated).
pub(super) fn real_output(
    name: String,
    vr: u32,
    unit: &'static str,
    display_unit: Option<&'static str>,
    description: String,
    index: usize,
    get: Getter,
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        unit: Some(unit),
        display_unit,
        description,
        min: None,
        max: None,
        non_empty: false,
        index,
        get,
        set: None,
    }
}

#[allow(clippy::too_many_arguments)]
/// Rows for an output of each of `count` wheels or wheelsets: names `PREFIX[k].FIELD`, value
/// references `vr_base + 100 (k - 1)`, getter called with k = 1..count.
pub fn per_index(
    prefix: &str,
    field: &str,
    count: usize,
    vr_base: u32,
    unit: &'static str,
    display_unit: Option<&'static str>,
    description: &str,
    get: Getter,
) -> Vec<Variable> {
    (1..=count)
        .map(|k| {
            real_output(
                format!("{prefix}[{k}].{field}"),
                vr_base + 100 * (k as u32 - 1),
                unit,
                display_unit,
                format!("{description} ({prefix} {k})"),
                k,
                get,
            )
        })
        .collect()
}

/// The type of a model field a row reads and writes, as an FMI value: `f64` Real, `i32`
/// Integer, `bool` Boolean, `String` String. `field!` picks the conversion by the field's type.
trait FieldValue: Sized {
    fn to_value(&self) -> Value;
    /// The field's value from `v`, None for a value of another type.
    fn from_value(v: &Value) -> Option<Self>;
}

impl FieldValue for f64 {
    fn to_value(&self) -> Value {
        Value::Real(*self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Real(x) => Some(*x),
            _ => None,
        }
    }
}

impl FieldValue for i32 {
    fn to_value(&self) -> Value {
        Value::Integer(*self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Integer(x) => Some(*x),
            _ => None,
        }
    }
}

impl FieldValue for bool {
    fn to_value(&self) -> Value {
        Value::Boolean(*self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Boolean(x) => Some(*x),
            _ => None,
        }
    }
}

impl FieldValue for String {
    fn to_value(&self) -> Value {
        Value::String(self.clone())
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::String(s) => Some(s.clone()),
            _ => None,
        }
    }
}

/// Getter and setter of a field of the model (Real, Integer, Boolean or String by the field's
/// type, `FieldValue`), as fn pointers.
macro_rules! field {
    ($($f:ident).+) => {
        (
            (|m: &Model, _: usize| FieldValue::to_value(&m.$($f).+)) as Getter,
            (|m: &mut Model, _: usize, v: &Value| {
                if let Some(x) = FieldValue::from_value(v) {
                    m.$($f).+ = x;
                }
            }) as Setter,
        )
    };
}

/// The variable table, in the order of `<ModelVariables>`.
pub fn table() -> Vec<Variable> {
    use Variability::{Fixed, Tunable};
    let mut t = vec![
        real_param("speed", 1, Tunable, "m/s", Some("km/h"), (0.1, 100.0),
            "Vehicle speed v along the route (paper: 80, 100, 120 km/h); tunable between steps; at least 0.1 m/s (the creepages divide by it)",
            field!(params.speed)),
        real_param("superelevation", 2, Fixed, "m", Some("mm"), (0.0, 0.2),
            "Super-elevation h_t of the outer (left, high) rail in the circle (paper: 100-180 mm)",
            field!(params.superelevation)),
        real_param("rail_cant", 3, Fixed, "1", None, (0.0, 0.1),
            "Rail cant (inclination) alpha_t as a number 1/N: 0.025 for 1:40 (paper: 1/20, 1/30, 1/40)",
            field!(params.rail_cant)),
        real_param("friction_coefficient", 4, Fixed, "1", None, (0.01, 1.0),
            "Coulomb friction coefficient f = f' between wheel and rail (paper: 0.3); 0.01 to 1",
            field!(params.friction_coefficient)),
        real_param("wear_coefficient", 5, Fixed, "kg/J", None, (0.0, 1e-3),
            "Wear coefficient C_w: mass removed per frictional work, kg/J. The paper writes 1e-9 kg/(N m); its Table 1 magnitudes follow only with the work density in N/mm, i.e. 1e-6 kg/J, the default here",
            field!(params.wear_coefficient)),
        real_param("curve.radius", 10, Fixed, "m", None, (50.0, 1.0e5),
            "Radius R_0 of the circular curve (paper: 800 m); the curve bends to the right. At least a / psi_max (104 m): below it the leading wheelset's attack angle leaves the contact table (refused at initialization)",
            field!(params.curve.radius)),
        real_param("curve.circle_length", 11, Fixed, "m", None, (0.0, 1.0e4),
            "Length l_c of the circular arc (paper: 200 m)",
            field!(params.curve.circle_length)),
        real_param("curve.transition_length", 12, Fixed, "m", None, (0.0, 1.0e3),
            "Length l_ct of each clothoid transition curve (paper: 120 m)",
            field!(params.curve.transition_length)),
        real_param("curve.tangent_length", 13, Fixed, "m", None, (0.0, 1.0e4),
            "Length of the tangent track before and after the curve (not in the paper)",
            field!(params.curve.tangent_length)),
        string_param("wheel_profile", 1,
            "Wheel profile: a built-in name (S1002, LMA, or LM: the paper's wheel, APPROXIMATE, built from a digitised copy) or a profile file (resource name or path)",
            field!(params.wheel_profile)),
        string_param("rail_profile", 2,
            "Rail profile: a built-in name (60E1 or UIC60, or CHN60: the paper's rail) or a profile file (resource name or path)",
            field!(params.rail_profile)),
        real_param("wear.scale", 20, Fixed, "1", None, (1e-6, 1e9),
            "Real vehicle passes each simulated pass stands for (acceleration of the wear prediction); the step guard lowers it when a pass would wear more than 10 um",
            field!(params.wear.scale)),
        real_param("wear.window", 24, Fixed, "m", None, (0.0, 1.0e5),
            "Length of the route interval around the analysis section (middle of the circle) the wear loop covers (contact samples, wear map); a pass ends when the trailing wheelset leaves it; 0: the whole route",
            field!(params.wear.window)),
        real_param("contact.element_size", 21, Fixed, "m", Some("mm"), (1e-5, 5e-3),
            "Element size of the rolling-contact grid in both directions (paper: 0.8 mm)",
            field!(params.contact.element_size)),
        real_param("contact.sample_spacing", 22, Fixed, "m", None, (1e-4, 0.5),
            "Spacing of the rolling-contact samples along the route outside the analysis section (default 0.1 m; at most the 0.5 m wear-map section)",
            field!(params.contact.sample_spacing)),
        real_param("contact.analysis_sample_spacing", 23, Fixed, "m", Some("mm"), (1e-4, 0.5),
            "Spacing of the rolling-contact samples inside the 0.5 m analysis section at the middle of the circle (default one element, 0.8 mm)",
            field!(params.contact.analysis_sample_spacing)),
        real_param("contact.normal_damping", 25, Fixed, "s/m", None, (0.0, 10.0),
            "Hunt and Crossley's damping alpha of the wheel-rail normal contact: load C_H delta^1.5 (1 + 3/2 alpha d(delta)/dt), an impact at normal speed v rebounding with e ~ 1 - alpha v (default 1 s/m: 0.9 at 0.1 m/s; not in the paper). 0: the paper's elastic eq. (1), whose loads in hard two-point flange contact of sharp curves can swing until the wheelset loses contact; the paper's case is unchanged to 4 digits",
            field!(params.contact.normal_damping)),
        real_param("track.gauge", 26, Fixed, "m", Some("mm"), (1.0, 1.7),
            "Track gauge between the gauge points of the two rails (default 1435 mm)",
            field!(params.placement.gauge)),
        real_param("track.gauge_depth", 27, Fixed, "m", Some("mm"), (0.0, 0.05),
            "Depth of the gauge point below the rail top; 0 (default): the rail profile's practice, 16 mm for CHN60 (Chinese), 14 mm for any other rail (EN 13848-1)",
            field!(params.placement.gauge_depth)),
        real_param("wheelset.back_to_back", 28, Fixed, "m", Some("mm"), (0.0, 1.6),
            "Back-to-back distance of the wheels' inner faces; 0 (default): the wheel profile's practice, 1353 mm for LM and LMA (Chinese), 1360 mm for any other wheel (EN 13260). The tread datums sit 70 mm outside the inner faces",
            field!(params.placement.back_to_back)),
        typed_param("wear.passes", 1, VarType::Integer, Some((1, 1_000_000)),
            "Simulated vehicle passes of one simulation: the route is run again on the worn rails",
            field!(params.wear.passes)),
        typed_param("track.modes", 2, VarType::Integer, Some((1, 2000)),
            "Modes of each rail beam (vertical, lateral, torsion) of the flexible track (paper: 120)",
            field!(params.track.modes)),
        typed_param("contact.nx", 3, VarType::Integer, Some((5, 200)),
            "Elements of the rolling-contact grid in the rolling direction (paper: 21)",
            field!(params.contact.nx)),
        typed_param("contact.ny", 4, VarType::Integer, Some((5, 200)),
            "Elements of the rolling-contact grid across the rail (paper: 21)",
            field!(params.contact.ny)),
        typed_param("fields_wheel", 5, VarType::Integer, Some((1, 4)),
            "Wheel 1..4 whose pressure, traction and stick/slip fields at the analysis section go to fields_file",
            field!(params.fields_wheel)),
        typed_param("contact.table_points", 6, VarType::Integer, Some((5, 100_001)),
            "Lateral wheelset positions of the contact-geometry table over -12..12 mm (default 241, 0.1 mm apart); fewer build the table faster at ExitInitializationMode but locate the contact jumps less well: on a rigid track 61 ran 500 m of the default route, 21 lost contact after 65 m",
            field!(params.contact.table_points)),
        typed_param("track.flexible", 1, VarType::Boolean, None,
            "true: the flexible track of the paper (rail beams, sleepers, ballast); false: a rigid track",
            field!(params.track.flexible)),
        typed_param("contact.transient_at_analysis", 2, VarType::Boolean, None,
            "true: transient rolling from rest in steps of one element (the paper's Fig. 13) at the analysis section; false: steady rolling",
            field!(params.contact.transient_at_analysis)),
        typed_param("contact.worker_thread", 3, VarType::Boolean, None,
            "true: the contact samples are solved on two worker threads (one per wheelset) beside the dynamics (same results, about 1.4 times as fast on two free cores); false: all on the calling thread",
            field!(params.contact.worker_thread)),
        typed_param("speed_from_input", 4, VarType::Boolean, None,
            "true: the vehicle runs at the input speed_input, which may change at every step (route positions, contact samples and the wear per metre follow the actual speed); false: at the tunable parameter speed",
            field!(params.speed_from_input)),
        {
            let mut v = string_param("fields_file", 3,
                "File the chosen wheel's pressure, traction and stick/slip fields at the analysis section are written to (CSV, or JSON by the .json extension); empty: none",
                field!(params.fields_file));
            v.non_empty = false;
            v
        },
        real_output("position".to_string(), 100, "m", None,
            "Position of the bogie centre along the route (m from the route start; restarts with each pass)".to_string(), 0,
            |m, _| Value::Real(m.position)),
    ];
    t.extend(super::inputs::rows());
    t.extend(super::outputs::rows());
    t.extend(irregularity_rows());
    // Rows added later keep the earlier rows' XML indices.
    t.push(typed_param("track.newmark", 5, VarType::Boolean, None,
        "true: the flexible track integrated by Newmark's average acceleration (implicit; the vehicle by Zhai's explicit method, the wheel-rail forces at each step's end with the track's predictors), so that its top rail mode no longer sets the internal step; false (default): the track by Zhai's explicit method with the vehicle",
        field!(params.track.newmark)));
    t.shrink_to_fit();
    t
}

/// The track irregularity's parameters (after the outputs: rows added later keep the earlier
/// rows' XML indices).
fn irregularity_rows() -> Vec<Variable> {
    use Variability::Fixed;
    vec![
        {
            let mut v = string_param("track.irregularity_spectrum", 10,
                "Track irregularity spectrum generated along the route (not in the paper): none (default), fra1 .. fra6 (US FRA track classes, 6 the best), german_low, german_high (vertical profile, alignment and cross-level)",
                field!(params.track.irregularity.spectrum));
            v.non_empty = true;
            v
        },
        {
            let mut v = string_param("track.irregularity_file", 11,
                "CSV file of the rails' irregularities (resource name or path): s, left lateral, left vertical, right lateral, right vertical in m (lateral +right, vertical +down; left = the high rail), linear in s, added to a generated spectrum; empty (default): none",
                field!(params.track.irregularity.file));
            v.non_empty = false;
            v
        },
        typed_param("track.irregularity_seed", 10, VarType::Integer, Some((0, i32::MAX)),
            "Seed of the random phases of the generated irregularity: the same seed, spectrum, band and route give the same track",
            field!(params.track.irregularity.seed)),
        real_param("track.irregularity_wavelength_min", 40, Fixed, "m", None, (0.1, 100.0),
            "Shortest wavelength of the generated irregularity (default 1 m)",
            field!(params.track.irregularity.wavelength_min)),
        real_param("track.irregularity_wavelength_max", 41, Fixed, "m", None, (1.0, 1000.0),
            "Longest wavelength of the generated irregularity (default 120 m); above the shortest",
            field!(params.track.irregularity.wavelength_max)),
        real_param("track.irregularity_scale", 42, Fixed, "1", None, (0.0, 100.0),
            "Factor on the generated irregularity's amplitudes (default 1: the spectrum as published)",
            field!(params.track.irregularity.scale)),
    ]
}

/// Value references below this are looked up in a dense array per base type (all of RailWear's
/// are), any larger one in a hash map.
const DENSE_VR_LIMIT: u32 = 1 << 16;
/// Marks a value reference without a variable in the dense arrays.
const NO_ROW: u32 = u32::MAX;

/// The table with fast lookup by (type, value reference). Each FMU instance builds its own at
/// fmi2Instantiate and keeps it (no process-wide copy: a static would outlive a dlclose).
#[derive(Clone, Debug)]
pub struct VariableTable {
    pub vars: Vec<Variable>,
    /// Row index by value reference, per base type (in the order of [`VarType`]); [`NO_ROW`]
    /// where there is none.
    dense: [Vec<u32>; 4],
    /// Rows of value references from [`DENSE_VR_LIMIT`] on.
    sparse: HashMap<(VarType, u32), usize>,
}

impl VariableTable {
    /// Builds the lookup; fails on a duplicate value reference within one base type.
    pub fn new(vars: Vec<Variable>) -> Result<VariableTable, String> {
        let mut lookup = HashMap::new();
        for (i, v) in vars.iter().enumerate() {
            if lookup.insert((v.ty, v.vr), i).is_some() {
                return Err(format!(
                    "duplicate value reference {} for {} variable '{}'",
                    v.vr,
                    v.ty.xml_name(),
                    v.name
                ));
            }
        }
        let mut dense: [Vec<u32>; 4] = Default::default();
        let mut sparse = HashMap::new();
        for ((ty, vr), i) in lookup {
            if vr < DENSE_VR_LIMIT {
                let d = &mut dense[ty as usize];
                if d.len() <= vr as usize {
                    d.resize(vr as usize + 1, NO_ROW);
                }
                d[vr as usize] = i as u32;
            } else {
                sparse.insert((ty, vr), i);
            }
        }
        Ok(VariableTable { vars, dense, sparse })
    }

    /// The variable of type `ty` with value reference `vr`.
    pub fn find(&self, ty: VarType, vr: u32) -> Option<&Variable> {
        let i = if vr < DENSE_VR_LIMIT {
            match self.dense[ty as usize].get(vr as usize) {
                Some(&i) if i != NO_ROW => i as usize,
                _ => return None,
            }
        } else {
            *self.sparse.get(&(ty, vr))?
        };
        Some(&self.vars[i])
    }

    /// The row of the variable called `name`, if any.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }
}

impl Default for VariableTable {
    fn default() -> Self {
        VariableTable::new(table()).expect("the variable table has unique value references")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;
    use std::collections::HashSet;

    /// Every row is found by its (type, value reference), in the dense arrays or the map; a
    /// value reference without a row is not.
    #[test]
    fn lookup_finds_every_row_and_nothing_else() {
        let t = VariableTable::default();
        for v in &t.vars {
            assert_eq!(t.find(v.ty, v.vr).map(|f| &f.name), Some(&v.name));
        }
        assert!(t.find(VarType::Real, 0).is_none());
        assert!(t.find(VarType::Boolean, 100).is_none());
        assert!(t.find(VarType::Real, u32::MAX).is_none());
        let mut far = t.vars[0].clone();
        far.vr = DENSE_VR_LIMIT + 7;
        let t2 = VariableTable::new(vec![t.vars[0].clone(), far]).unwrap();
        assert_eq!(
            t2.find(VarType::Real, DENSE_VR_LIMIT + 7).map(|v| v.vr),
            Some(DENSE_VR_LIMIT + 7)
        );
        assert_eq!(t2.find(VarType::Real, 1).map(|v| v.vr), Some(1));
        assert!(t2.find(VarType::Real, 2).is_none());
    }

    #[test]
    fn names_unique_and_structured() {
        let t = table();
        let mut names = HashSet::new();
        for v in &t {
            assert!(names.insert(v.name.clone()), "duplicate name {}", v.name);
            // Structured naming: B-names [_A-Za-z][_A-Za-z0-9]* with optional [k], joined by '.'.
            for part in v.name.split('.') {
                let base = part.split('[').next().unwrap();
                let mut c = base.chars();
                let first = c.next().unwrap();
                assert!(first.is_ascii_alphabetic() || first == '_', "{}", v.name);
                assert!(c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_'), "{}", v.name);
            }
        }
        VariableTable::new(t).unwrap();
    }

    #[test]
    fn causality_variability_initial_combinations_are_legal() {
        // The legal combinations of FMI 2.0 section 2.2.7 (table of causality x variability).
        for v in table() {
            let ok = match v.causality {
                Causality::Parameter | Causality::CalculatedParameter => {
                    matches!(v.variability, Variability::Fixed | Variability::Tunable)
                }
                Causality::Input => {
                    matches!(v.variability, Variability::Discrete | Variability::Continuous)
                }
                Causality::Output => matches!(
                    v.variability,
                    Variability::Constant | Variability::Discrete | Variability::Continuous
                ),
                Causality::Local => true,
            };
            assert!(ok, "illegal causality/variability for {}", v.name);
            if v.causality == Causality::Parameter {
                assert_eq!(v.effective_initial(), Some(Initial::Exact), "{}", v.name);
            }
            if v.ty != VarType::Real {
                assert_ne!(v.variability, Variability::Continuous, "{}", v.name);
            }
            assert_eq!(v.has_start(), v.start().is_some());
            assert_eq!(
                v.set.is_some(),
                matches!(v.causality, Causality::Parameter | Causality::Input),
                "{}",
                v.name
            );
        }
    }

    #[test]
    fn start_values_are_the_defaults_and_within_range() {
        let p = Params::default();
        let t = VariableTable::default();
        assert_eq!(t.find(VarType::Real, 1).unwrap().start(), Some(Value::Real(p.speed)));
        assert_eq!(t.find(VarType::String, 2).unwrap().start(), Some(Value::String("60E1".into())));
        for v in &t.vars {
            if let Some(s) = v.start() {
                v.check(&s).unwrap_or_else(|e| panic!("{}: {e}", v.name));
            }
        }
    }

    #[test]
    fn set_refuses_nan_range_and_type_and_keeps_previous() {
        let t = VariableTable::default();
        let mut m = Model::new(Params::default());
        let speed = t.find(VarType::Real, 1).unwrap();
        speed.set_value(&mut m, &Value::Real(30.0)).unwrap();
        for bad in [
            Value::Real(f64::NAN),
            Value::Real(f64::INFINITY),
            Value::Real(-1.0),
            Value::Real(0.0),
            Value::Real(100.5),
            Value::Integer(3),
        ] {
            let e = speed.set_value(&mut m, &bad).unwrap_err().to_string();
            assert!(e.contains("speed"), "{e}");
            assert_eq!(m.params.speed, 30.0);
        }
        let e = speed.set_value(&mut m, &Value::Real(-1.0)).unwrap_err();
        assert!(matches!(e, Refusal::OutOfRange(_)), "{e}");
        assert!(e.to_string().contains("[0.1, 100]"), "message names the range: {e}");
        let pos = t.find(VarType::Real, 100).unwrap();
        assert!(pos.set_value(&mut m, &Value::Real(1.0)).is_err());
        let w = t.find(VarType::String, 1).unwrap();
        assert!(w.set_value(&mut m, &Value::String("  ".into())).is_err());
        assert_eq!(m.params.wheel_profile, "S1002");
    }

    #[test]
    fn real_text_round_trips() {
        for x in [100.0 / 3.6, 1e-6, 0.025, 57.29577951308232, 1e-300, 12345678.9, 0.0, -3.5e20] {
            let s = format_real(x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
        }
    }

    #[test]
    fn per_index_rows_are_numbered_and_read_their_index() {
        let rows =
            per_index("wheel", "normal_load", 4, 1000, "N", Some("kN"), "Normal load", |_, k| {
                Value::Real(k as f64)
            });
        let m = Model::new(Params::default());
        assert_eq!(rows.len(), 4);
        assert_eq!(rows[2].name, "wheel[3].normal_load");
        assert_eq!(rows[2].vr, 1200);
        assert_eq!((rows[3].get)(&m, rows[3].index), Value::Real(4.0));
    }
}
