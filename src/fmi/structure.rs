//! The order of `<ModelVariables>` after the structure of the names.
//!
//! FMI 2.0.4 §2.2.9 asks that "all array elements are given in a consecutive sequence of
//! ScalarVariables", and importers that rebuild arrays or records from structured names
//! (`wheelset[1].y`, `wheelset[1].left.unloading`, …) expect every record and every array
//! element to be one run of rows. [`grouped_by_structure`] gives a table that order by
//! construction: the rows form a tree of their name components (`wheelset`, `[1]`, `left`,
//! `unloading`), each node's children keep the order in which they first appear in the model's
//! table, and the rows are read off the tree depth first. So every prefix of components is
//! contiguous whatever order the model lists its rows in, and rows that already were contiguous
//! keep their relative order. [`scattered_prefixes`] is the check the table validation applies.

use std::collections::HashMap;

use super::model::Variable;

/// The components of a structured name: the parts between the dots, with each array subscript
/// `[i,j]` a component of its own after its identifier (`wheelset[1].y` →
/// `wheelset`, `[1]`, `y`). Dots and brackets inside quoted parts (`'a.b'`) do not split.
pub fn name_components(name: &str) -> Vec<&str> {
    let mut components = Vec::new();
    let mut start = 0;
    let mut quoted = false;
    let mut escaped = false;
    for (offset, c) in name.char_indices() {
        if quoted {
            match (escaped, c) {
                (true, _) => escaped = false,
                (false, '\\') => escaped = true,
                (false, '\'') => quoted = false,
                _ => {}
            }
            continue;
        }
        match c {
            '\'' => quoted = true,
            '.' => {
                if offset > start {
                    components.push(&name[start..offset]);
                }
                start = offset + 1;
            }
            '[' => {
                if offset > start {
                    components.push(&name[start..offset]);
                }
                start = offset;
            }
            ']' => {
                components.push(&name[start..=offset]);
                start = offset + 1;
            }
            _ => {}
        }
    }
    if start < name.len() {
        components.push(&name[start..]);
    }
    components
}

/// The rows reordered so that every prefix of name components is contiguous (see the module
/// documentation); the value references are not touched.
pub fn grouped_by_structure(variables: Vec<Variable>) -> Vec<Variable> {
    let keys: Vec<Vec<String>> = variables
        .iter()
        .map(|variable| {
            name_components(&variable.name)
                .into_iter()
                .map(str::to_string)
                .collect()
        })
        .collect();
    let mut order = Vec::with_capacity(variables.len());
    append_grouped(&keys, (0..variables.len()).collect(), 0, &mut order);
    let mut slots: Vec<Option<Variable>> = variables.into_iter().map(Some).collect();
    order
        .into_iter()
        .filter_map(|index| slots[index].take())
        .collect()
}

/// Appends the rows `members` (indices into `keys`, in table order) grouped by their component
/// at `depth`: groups in the order of their first member, a row without that component where
/// it stands.
fn append_grouped(keys: &[Vec<String>], members: Vec<usize>, depth: usize, out: &mut Vec<usize>) {
    let mut groups: Vec<(Option<&str>, Vec<usize>)> = Vec::new();
    let mut group_of: HashMap<&str, usize> = HashMap::new();
    for member in members {
        match keys[member].get(depth) {
            None => groups.push((None, vec![member])),
            Some(component) => match group_of.get(component.as_str()) {
                Some(&group) => groups[group].1.push(member),
                None => {
                    group_of.insert(component.as_str(), groups.len());
                    groups.push((Some(component.as_str()), vec![member]));
                }
            },
        }
    }
    for (component, group) in groups {
        match component {
            None => out.extend(group),
            Some(_) => append_grouped(keys, group, depth + 1, out),
        }
    }
}

/// The prefixes of name components (written as `wheelset[1].left`) whose rows are not one
/// contiguous run in `names`, in the order of their first row.
pub fn scattered_prefixes<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    // prefix -> (first position, last position, rows)
    let mut spans: HashMap<String, (usize, usize, usize)> = HashMap::new();
    for (position, name) in names.into_iter().enumerate() {
        let components = name_components(name);
        let mut prefix = String::new();
        for component in components.iter().take(components.len().saturating_sub(1)) {
            if !prefix.is_empty() && !component.starts_with('[') {
                prefix.push('.');
            }
            prefix.push_str(component);
            let span = spans
                .entry(prefix.clone())
                .or_insert((position, position, 0));
            span.1 = position;
            span.2 += 1;
        }
    }
    let mut scattered: Vec<(usize, String)> = spans
        .into_iter()
        .filter(|(_, (first, last, rows))| last - first + 1 != *rows)
        .map(|(prefix, (first, _, _))| (first, prefix))
        .collect();
    scattered.sort();
    scattered.into_iter().map(|(_, prefix)| prefix).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn components_split_dots_and_subscripts_but_not_quoted_parts() {
        assert_eq!(
            name_components("wheelset[1].left.unloading"),
            ["wheelset", "[1]", "left", "unloading"]
        );
        assert_eq!(name_components("a[1,2].b"), ["a", "[1,2]", "b"]);
        assert_eq!(name_components("'x.y[3]'.z"), ["'x.y[3]'", "z"]);
        assert_eq!(name_components("time"), ["time"]);
    }

    fn names(rows: &[Variable]) -> Vec<&str> {
        rows.iter().map(|row| row.name.as_ref()).collect()
    }

    #[test]
    fn interleaved_records_and_arrays_become_contiguous_in_first_appearance_order() {
        let table: Vec<Variable> = [
            "v",
            "w[1].y",
            "w[2].y",
            "f[1].y",
            "w[1].left.n",
            "w[2].left.n",
            "w[1].right.n",
            "f[1].z",
            "w_geometry.gauge",
            "v2",
        ]
        .iter()
        .enumerate()
        .map(|(k, name)| Variable::real(name.to_string(), k as u32 + 1))
        .collect();
        let before = names(&table)
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>();
        assert_eq!(
            scattered_prefixes(before.iter().map(String::as_str)),
            ["w", "w[1]", "w[2]", "f", "f[1]"]
        );
        let grouped = grouped_by_structure(table);
        assert_eq!(
            names(&grouped),
            [
                "v",
                "w[1].y",
                "w[1].left.n",
                "w[1].right.n",
                "w[2].y",
                "w[2].left.n",
                "f[1].y",
                "f[1].z",
                "w_geometry.gauge",
                "v2"
            ]
        );
        assert!(scattered_prefixes(names(&grouped)).is_empty());
        let references: Vec<u32> = grouped.iter().map(|row| row.value_reference).collect();
        assert_eq!(references, [1, 2, 5, 7, 3, 6, 4, 8, 9, 10]);
    }
}
