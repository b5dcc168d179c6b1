//! Human-readable documentation generated from a model's variable table: the FMU's
//! `documentation/index.html` and a Markdown table for the README (one source of truth with
//! `modelDescription.xml`).

use super::model::{Causality, CoSimModel, StartValue, Variable};
use super::structure::name_components;
use super::table::VariableTable;

/// Escapes text for HTML element content and attribute values.
fn escape_html(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

/// The start value as text (empty when the variable has none).
fn start_text(variable: &Variable) -> String {
    match &variable.start {
        None => String::new(),
        Some(StartValue::Real(v)) => format!("{v}"),
        Some(StartValue::Integer(v)) => format!("{v}"),
        Some(StartValue::Boolean(v)) => format!("{v}"),
        Some(StartValue::String(v)) => format!("\"{v}\""),
    }
}

/// The columns of the documentation tables for one variable.
fn columns(variable: &Variable) -> [String; 6] {
    [
        variable.name.to_string(),
        variable.causality.as_str().to_string(),
        variable.variability.as_str().to_string(),
        variable.unit.as_deref().unwrap_or("").to_string(),
        start_text(variable),
        variable.description.to_string(),
    ]
}

const HEADER: [&str; 6] = [
    "name",
    "causality",
    "variability",
    "unit",
    "start",
    "description",
];

/// `documentation/index.html` for model `M`: its description, the interface picture (inputs,
/// outputs, parameter groups), the units, and every variable with causality, variability,
/// unit, start value and description.
pub fn documentation_html<M: CoSimModel>() -> Result<String, String> {
    let table = VariableTable::for_model::<M>()?;
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}</title>\n\
<style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}\
td,th{{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left}}th{{background:#eee}}</style>\n\
</head>\n<body>\n<h1>{name}</h1>\n<p>{description}</p>\n<p>FMI 2.0 Co-Simulation, model identifier <code>{id}</code>.</p>\n",
        name = escape_html(M::MODEL_NAME),
        description = escape_html(M::DESCRIPTION),
        id = escape_html(M::MODEL_IDENTIFIER),
    );
    html.push_str("<h2>Interface</h2>\n");
    html.push_str(&interface_svg::<M>(table.variables()));
    html.push_str(&units_table::<M>());
    html.push_str("<h2>Variables</h2>\n<table>\n<tr>");
    for h in HEADER {
        html.push_str(&format!("<th>{h}</th>"));
    }
    html.push_str("</tr>\n");
    for variable in table.variables() {
        html.push_str("<tr>");
        for cell in columns(variable) {
            html.push_str(&format!("<td>{}</td>", escape_html(&cell)));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</table>\n</body>\n</html>\n");
    Ok(html)
}

/// A variable's label in the interface picture: `name [unit]`.
fn port_label(variable: &Variable) -> String {
    match variable.unit.as_deref() {
        Some(unit) => format!("{} [{unit}]", variable.name),
        None => variable.name.to_string(),
    }
}

/// The parameter groups (first name component) with their number of parameters, in table
/// order.
fn parameter_groups(variables: &[Variable]) -> Vec<(String, usize)> {
    let mut groups: Vec<(String, usize)> = Vec::new();
    for variable in variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let group = name_components(&variable.name)
            .first()
            .map_or_else(String::new, |first| first.to_string());
        match groups.iter_mut().find(|(name, _)| *name == group) {
            Some((_, count)) => *count += 1,
            None => groups.push((group, 1)),
        }
    }
    groups
}

/// The interface picture: the model as a block, the inputs as arrows on the left, the
/// outputs on the right, the parameter groups above (inline SVG, no script, no external file).
fn interface_svg<M: CoSimModel>(variables: &[Variable]) -> String {
    const ROW: usize = 18;
    const SIDE: usize = 300;
    const BLOCK: usize = 220;
    let inputs: Vec<&Variable> = variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    let outputs: Vec<&Variable> = variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let groups = parameter_groups(variables);
    let top = ROW * (groups.len() + 2);
    let ports = inputs.len().max(outputs.len()).max(1);
    let block_height = ROW * (ports + 1);
    let width = 2 * SIDE + BLOCK;
    let height = top + block_height + ROW;
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         font-family=\"sans-serif\" font-size=\"12\" role=\"img\" aria-label=\"interface of {name}\">\n\
         <rect x=\"{SIDE}\" y=\"{top}\" width=\"{BLOCK}\" height=\"{block_height}\" fill=\"#eef\" stroke=\"#336\"/>\n\
         <text x=\"{centre}\" y=\"{label_y}\" text-anchor=\"middle\" font-weight=\"bold\">{name}</text>\n\
         <text x=\"{centre}\" y=\"{ROW}\" text-anchor=\"middle\" font-weight=\"bold\">parameters (number per group)</text>\n",
        name = escape_html(M::MODEL_NAME),
        centre = SIDE + BLOCK / 2,
        label_y = top + block_height / 2,
    );
    for (k, (group, count)) in groups.iter().enumerate() {
        svg.push_str(&format!(
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}.* ({count})</text>\n",
            SIDE + BLOCK / 2,
            ROW * (k + 2),
            escape_html(group)
        ));
    }
    svg.push_str(&format!(
        "<line x1=\"{x}\" y1=\"{y1}\" x2=\"{x}\" y2=\"{top}\" stroke=\"#336\"/>\n",
        x = SIDE + BLOCK / 2,
        y1 = ROW * (groups.len() + 1) + 4,
    ));
    for (k, input) in inputs.iter().enumerate() {
        let y = top + ROW * (k + 1);
        svg.push_str(&format!(
            "<line x1=\"{}\" y1=\"{y}\" x2=\"{SIDE}\" y2=\"{y}\" stroke=\"#363\"/>\
             <polygon points=\"{SIDE},{y} {},{} {},{}\" fill=\"#363\"/>\
             <text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n",
            SIDE - 80,
            SIDE - 6,
            y - 4,
            SIDE - 6,
            y + 4,
            SIDE - 84,
            y + 4,
            escape_html(&port_label(input))
        ));
    }
    let right = SIDE + BLOCK;
    for (k, output) in outputs.iter().enumerate() {
        let y = top + ROW * (k + 1);
        svg.push_str(&format!(
            "<line x1=\"{right}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"#633\"/>\
             <polygon points=\"{},{y} {},{} {},{}\" fill=\"#633\"/>\
             <text x=\"{}\" y=\"{}\">{}</text>\n",
            right + 80,
            right + 80,
            right + 74,
            y - 4,
            right + 74,
            y + 4,
            right + 84,
            y + 4,
            escape_html(&port_label(output))
        ));
    }
    svg.push_str("</svg>\n");
    svg
}

/// The units of model `M`: name, SI base units, display units.
fn units_table<M: CoSimModel>() -> String {
    let mut html = String::from(
        "<h2>Units</h2>\n<table>\n<tr><th>unit</th><th>in SI base units</th><th>display units</th></tr>\n",
    );
    for unit in M::units() {
        let base = unit.base_unit.map_or_else(String::new, |base| {
            let exponents = [
                ("kg", base.kg),
                ("m", base.m),
                ("s", base.s),
                ("A", base.a),
                ("K", base.k),
                ("mol", base.mol),
                ("cd", base.cd),
                ("rad", base.rad),
            ];
            let parts: Vec<String> = exponents
                .iter()
                .filter(|(_, exponent)| *exponent != 0)
                .map(|(symbol, exponent)| match exponent {
                    1 => symbol.to_string(),
                    _ => format!("{symbol}^{exponent}"),
                })
                .collect();
            if parts.is_empty() {
                "1".to_string()
            } else {
                parts.join("·")
            }
        });
        let displays: Vec<String> = unit
            .display_units
            .iter()
            .map(|display| format!("{} = {} × {}", display.name, display.factor, unit.name))
            .collect();
        html.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape_html(&unit.name),
            escape_html(&base),
            escape_html(&displays.join(", "))
        ));
    }
    html.push_str("</table>\n");
    html
}

/// The variables of model `M` as a Markdown table.
pub fn variables_markdown<M: CoSimModel>() -> Result<String, String> {
    variables_markdown_of::<M>(|_| true)
}

/// The variables of model `M` that `keep` selects, in table order, as a Markdown table (e.g.
/// the inputs and outputs for the README).
pub fn variables_markdown_of<M: CoSimModel>(
    keep: impl Fn(&Variable) -> bool,
) -> Result<String, String> {
    let table = VariableTable::for_model::<M>()?;
    let mut md = format!("| {} |\n", HEADER.join(" | "));
    md.push_str(&format!("|{}\n", "---|".repeat(HEADER.len())));
    for variable in table.variables().iter().filter(|variable| keep(variable)) {
        let cells: Vec<String> = columns(variable)
            .iter()
            .map(|c| c.replace('|', "\\|"))
            .collect();
        md.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
    Ok(md)
}
