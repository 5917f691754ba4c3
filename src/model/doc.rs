//! `documentation/index.html` of the FMU, generated from the variable table.

use super::variables::{Variable, UNITS};
use super::xml::{default_stop_time, CITATION, DEFAULT_STEP, LOG_CATEGORIES};

/// Escapes text for HTML element content and attribute values.
pub fn escape_html(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

fn display_factor(unit: &str, display: &str) -> Option<f64> {
    UNITS
        .iter()
        .find(|u| u.name == unit)?
        .display
        .iter()
        .find(|(n, _)| *n == display)
        .map(|(_, f)| *f)
}

fn variable_row(v: &Variable) -> String {
    let unit = v.unit.unwrap_or("");
    let start = match v.start() {
        Some(s) => {
            let text = s.xml_text();
            match (v.display_unit, s) {
                (Some(d), super::variables::Value::Real(x)) => match display_factor(unit, d) {
                    Some(f) => format!("{text} ({} {d})", super::variables::format_real(x * f)),
                    None => text,
                },
                _ => text,
            }
        }
        None => "(computed)".to_string(),
    };
    let range = match (v.min, v.max) {
        (Some(a), Some(b)) => {
            format!("[{}, {}]", super::variables::format_real(a), super::variables::format_real(b))
        }
        _ => String::new(),
    };
    format!(
        "<tr><td><code>{}</code></td><td>{}</td><td>{} {}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        escape_html(&v.name),
        v.vr,
        v.ty.xml_name(),
        v.causality.xml_name(),
        v.variability.xml_name(),
        escape_html(unit),
        escape_html(v.display_unit.unwrap_or("")),
        escape_html(&format!("{start} {range}")),
        escape_html(&v.description),
    )
}

/// The platforms a build can pack, as (FMI platform, binary, what it runs on).
pub const PLATFORMS: [(&str, &str, &str); 2] = [
    ("linux64", "binaries/linux64/RailWear.so", "x86-64 Linux, glibc 2.34 or newer"),
    ("win64", "binaries/win64/RailWear.dll", "x86-64 Windows 10 or newer"),
];

/// The platforms section: the binaries of `platforms` (FMI names) this FMU holds.
fn platforms_html(platforms: &[&str]) -> String {
    let mut items = String::new();
    for p in platforms {
        match PLATFORMS.iter().find(|(name, _, _)| name == p) {
            Some((name, bin, runs_on)) => items.push_str(&format!(
                "<li><code>{name}</code>: <code>{bin}</code>, for {}</li>\n",
                escape_html(runs_on)
            )),
            None => items.push_str(&format!("<li><code>{}</code></li>\n", escape_html(p))),
        }
    }
    format!(
        "<h2>Platforms</h2>\n<p>This FMU holds binaries for:</p><ul>\n{items}</ul>\n<p>One \
         modelDescription.xml serves them all; no darwin64 binary (no macOS SDK to build it \
         with).</p>\n"
    )
}

/// The documentation page: what the model is, every variable, the platforms it holds
/// binaries for (FMI names), the citation, the limits.
pub fn index_html(vars: &[Variable], platforms: &[&str]) -> String {
    let mut rows = String::new();
    for v in vars {
        rows.push_str(&variable_row(v));
    }
    let mut cats = String::new();
    for (n, d) in LOG_CATEGORIES {
        cats.push_str(&format!("<li><code>{n}</code>: {}</li>\n", escape_html(d)));
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>RailWear FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px;vertical-align:top}}</style>
</head><body>
<h1>RailWear {version}</h1>
<p>RailWear is an FMI 2.0 Co-Simulation FMU of the coupled vehicle-track-contact-wear model of a
half passenger car running through a curve (tangent, clothoid transition, circle, transition,
tangent), after {citation}. It is meant for railway track and vehicle engineers who want the
wheel-rail forces, contact stresses and rail wear of curving inside a co-simulation.</p>
<h2>State of the model</h2>
<p>The FMU runs the coupled model: the half vehicle on the flexible track (or a rigid one)
through the curve, the wheel-rail contact geometry, Kalker's non-Hertzian rolling contact at
every contact sample along the route, and the frictional-work wear of both rails over one or
more passes, the worn rails fed back to the contact. A variable appears in this FMU only when a
model part computes it: the FMU never reports a number that no model computed. The table below
is the complete list of what this build offers. Values named <code>analysis.*</code> are held
at the analysis section, the middle of the circle (the paper's Fig. 15).</p>
<h2>Variables</h2>
<p>SI units inside; display units as listed. Structured names (<code>wheel[k].x</code>: wheels
1, 2 left and right of the leading wheelset, 3, 4 of the trailing one; the curve bends to the
right, the left rail is the high rail).</p>
<table><tr><th>name</th><th>vr</th><th>type, causality</th><th>variability</th><th>unit</th><th>display</th><th>start [range]</th><th>description</th></tr>
{rows}</table>
<h2>Default experiment</h2>
<p>Start 0 s, stop {stop} s (one pass at the default speed: the route plus half the wheelbase, until the trailing wheelset has left it), preferred step {step} s. The
FMU accepts any positive step (canHandleVariableCommunicationStepSize).</p>
<h2>Capabilities</h2>
<ul><li>Variable communication step size; fmi2GetFMUstate/SetFMUstate and serialized states
(versioned, checksummed blobs that continue bit-identically, also in another instance).</li>
<li>No input derivatives, no output derivatives, no directional derivatives (these calls return fmi2Error).</li>
<li>Several instances per process; no global state.</li></ul>
{platforms}<h2>Log categories</h2><ul>
{cats}</ul>
<h2>Known limits</h2>
<ul><li>The paper used LM wheels on CHN60 rails. Built in: the wheels S1002, LMA and LM (the
paper's, APPROXIMATE: built from a digitised copy's arcs; the log warns when it is used) and the
rails 60E1 (UIC60) and CHN60; the defaults are S1002 and 60E1. Set <code>wheel_profile</code> /
<code>rail_profile</code> to a built-in name or a profile file. With LM or LMA on CHN60 the gauge is
measured 16 mm below the rail top and the back-to-back is 1353 mm unless
<code>track.gauge_depth</code> / <code>wheelset.back_to_back</code> say otherwise.</li>
<li>The paper's wear coefficient 1e-9 kg/(N m) is read as 1e-6 kg/J (work density in N/mm), which
reproduces its magnitudes; the paper itself notes that its wear rate looks faster than in practice.</li>
<li>Tables 1 and 2 of the paper are targets for trends and magnitudes, not digits.</li>
<li>One pass of the default case runs slower than real time (about 0.1-0.2 of real time on one core);
a change of <code>speed</code> and a restored FMU state rebuild the run's caches (about 1 s).</li></ul>
<h2>Citation</h2><p>{citation}</p>
</body></html>
"#,
        version = env!("CARGO_PKG_VERSION"),
        platforms = platforms_html(platforms),
        citation = escape_html(CITATION),
        stop = super::variables::format_real(default_stop_time()),
        step = super::variables::format_real(DEFAULT_STEP),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::variables::table;

    #[test]
    fn every_variable_is_documented() {
        let t = table();
        let html = index_html(&t, &["linux64"]);
        for v in &t {
            assert!(html.contains(&format!("<code>{}</code>", escape_html(&v.name))), "{}", v.name);
        }
        assert!(html.contains("Tribology International 42 (2009)"));
        // speed start shown in km/h: 100 km/h (27.777.. m/s x 3.6, rounding allowed).
        assert!(html.contains(" km/h)"), "speed start also shown in its display unit");
    }

    #[test]
    fn the_platforms_packed_are_listed() {
        let t = table();
        let one = index_html(&t, &["linux64"]);
        assert!(one.contains("binaries/linux64/RailWear.so") && !one.contains("RailWear.dll"));
        let both = index_html(&t, &["linux64", "win64"]);
        assert!(both.contains("binaries/linux64/RailWear.so"));
        assert!(both.contains("binaries/win64/RailWear.dll") && both.contains("Windows 10"));
    }

    #[test]
    fn escaping() {
        assert_eq!(escape_html("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
