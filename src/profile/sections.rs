//! The arcs and lines of an analytic profile ([`AnalyticProfile`]): each section's shape and
//! its exact height, slope and curvature (`±1/R` on an arc, 0 on a line), which the contact
//! geometry evaluates instead of a spline of sampled points. The description only; the reader
//! of a section table is [`super::analytic`].

/// The shape of one section, in the profile convention (metres, `z` upward).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SectionShape {
    /// Circular arc of radius `radius` about (`centre_y`, `centre_z`):
    /// `z = centre_z − sqrt(radius² − (y − centre_y)²)` when `convex` (the centre inside the
    /// wheel, file kind `arc upper`), `z = centre_z + sqrt(…)` when concave (`arc lower`).
    Arc {
        /// Lateral coordinate of the centre, m.
        centre_y: f64,
        /// Vertical coordinate of the centre, m.
        centre_z: f64,
        /// Radius, m.
        radius: f64,
        /// Whether the wheel is convex here (transverse curvature `+1/radius`).
        convex: bool,
    },
    /// Straight line `z = z0 + slope·(y − y0)`.
    Line {
        /// Lateral coordinate of the section's start point, m.
        y0: f64,
        /// Height at `y0`, m.
        z0: f64,
        /// `dz/dy`.
        slope: f64,
    },
}

impl SectionShape {
    /// Height `z`, slope `dz/dy` and second derivative `d²z/dy²` at `y` (m). An arc is
    /// evaluated on its circle; at a vertical tangent the derivatives are infinite.
    pub fn evaluate(&self, y: f64) -> [f64; 3] {
        match *self {
            SectionShape::Arc {
                centre_y,
                centre_z,
                radius,
                convex,
            } => {
                let x = y - centre_y;
                let q = (radius * radius - x * x).max(0.0).sqrt();
                let sign = if convex { -1.0 } else { 1.0 };
                [
                    centre_z + sign * q,
                    -sign * x / q,
                    -sign * radius * radius / (q * q * q),
                ]
            }
            SectionShape::Line { y0, z0, slope } => [z0 + slope * (y - y0), slope, 0.0],
        }
    }

    /// Transverse curvature, 1/m: `±1/radius` on an arc (positive where convex), 0 on a line.
    pub fn curvature(&self) -> f64 {
        match *self {
            SectionShape::Arc { radius, convex, .. } => {
                if convex {
                    1.0 / radius
                } else {
                    -1.0 / radius
                }
            }
            SectionShape::Line { .. } => 0.0,
        }
    }
}

/// One section of an [`AnalyticProfile`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    pub(super) number: usize,
    pub(super) line: usize,
    pub(super) y_from: f64,
    pub(super) y_to: f64,
    pub(super) shape: SectionShape,
}

impl Section {
    /// The section number of the table (1-based).
    pub fn number(&self) -> usize {
        self.number
    }

    /// The 1-based line of the section in its file.
    pub fn line(&self) -> usize {
        self.line
    }

    /// The lateral range `(from, to)` the profile evaluates on this section, m: from the end of
    /// the previous section (or this section's own start for the first) to this section's end.
    pub fn range(&self) -> (f64, f64) {
        (self.y_from, self.y_to)
    }

    /// The section's arc or line.
    pub fn shape(&self) -> SectionShape {
        self.shape
    }
}

/// A wheel profile defined by arcs and lines, evaluated exactly (the conventions are those of
/// the module `profile::sections`, the file format that of [`crate::profile::analytic`]).
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyticProfile {
    pub(super) sections: Vec<Section>,
}

impl AnalyticProfile {
    /// The sections, in order of increasing `y`.
    pub fn sections(&self) -> &[Section] {
        &self.sections
    }

    /// The lateral range of the profile, m.
    pub fn domain(&self) -> (f64, f64) {
        (
            self.sections[0].y_from,
            self.sections[self.sections.len() - 1].y_to,
        )
    }

    /// The section evaluated at `y`: the one whose range holds `y` (at a join, the section
    /// starting there), the first or last one outside the domain.
    pub fn section_at(&self, y: f64) -> &Section {
        let index = self.sections.partition_point(|s| s.y_to <= y);
        &self.sections[index.min(self.sections.len() - 1)]
    }

    /// Height `z`, slope `dz/dy` and second derivative `d²z/dy²` at `y`, m, exactly from the
    /// section there ([`SectionShape::evaluate`]).
    pub fn evaluate(&self, y: f64) -> [f64; 3] {
        self.section_at(y).shape.evaluate(y)
    }

    /// Transverse curvature at `y`, 1/m: `±1/R` of the arc there (convex positive), 0 on a line.
    pub fn curvature(&self, y: f64) -> f64 {
        self.section_at(y).shape.curvature()
    }

    /// The lateral range left when each outer end of the profile steeper than `max_slope`
    /// (`|dz/dy|`) is cut back to where it first is no steeper: on an arc, to the point where
    /// its slope equals `max_slope`; a section that is steeper throughout is dropped. `None`
    /// when no part of the profile is that flat.
    pub fn range_no_steeper_than(&self, max_slope: f64) -> Option<(f64, f64)> {
        let steep = |section: &Section, y: f64| section.shape.evaluate(y)[1].abs() > max_slope;
        // sin of the angle whose tangent is max_slope: |x| = R·sin on an arc.
        let sine = max_slope / max_slope.hypot(1.0);
        let mut low = None;
        for section in &self.sections {
            let (from, to) = section.range();
            if !steep(section, from) {
                low = Some(from);
                break;
            }
            if let SectionShape::Arc {
                centre_y, radius, ..
            } = section.shape
            {
                if from < centre_y && (to >= centre_y || !steep(section, to)) {
                    low = Some((centre_y - radius * sine).clamp(from, to));
                    break;
                }
            }
        }
        let mut high = None;
        for section in self.sections.iter().rev() {
            let (from, to) = section.range();
            if !steep(section, to) {
                high = Some(to);
                break;
            }
            if let SectionShape::Arc {
                centre_y, radius, ..
            } = section.shape
            {
                if to > centre_y && (from <= centre_y || !steep(section, from)) {
                    high = Some((centre_y + radius * sine).clamp(from, to));
                    break;
                }
            }
        }
        match (low, high) {
            (Some(low), Some(high)) if low < high => Some((low, high)),
            _ => None,
        }
    }
}
