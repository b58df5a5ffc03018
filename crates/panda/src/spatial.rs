//! Minimal spatial (6D) algebra in the base frame (Featherstone, "Rigid Body Dynamics
//! Algorithms", 2008, ch. 2), with 3-vectors instead of 6x6 matrices for speed.
//!
//! All spatial quantities are expressed in base-frame coordinates **at the base origin**:
//! a motion vector `(w, v)` holds the angular velocity and the velocity of the body-fixed point
//! that currently coincides with the base origin; a force vector `(n, f)` the moment about the
//! base origin and the resultant force. In these coordinates a joint axis does not need a
//! coordinate transform between links, and composite inertias are plain sums.

use nalgebra::{Matrix3, Vector3};

/// Spatial motion vector (angular; linear at the base origin).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    /// Angular part.
    pub w: Vector3<f64>,
    /// Linear part (of the body point at the base origin).
    pub v: Vector3<f64>,
}

/// Spatial force vector (moment about the base origin; force).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Force {
    /// Moment about the base origin.
    pub n: Vector3<f64>,
    /// Resultant force.
    pub f: Vector3<f64>,
}

/// Spatial inertia about the base origin: mass `m`, first moment `h = m c` and the rotational
/// inertia `i` about the base origin (`I_c + m (|c|^2 1 - c c^T)`, parallel-axis theorem).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Mass \[kg\].
    pub m: f64,
    /// First moment of mass `m c` \[kg m\].
    pub h: Vector3<f64>,
    /// Rotational inertia about the base origin \[kg m^2\].
    pub i: Matrix3<f64>,
}

impl Default for Inertia {
    fn default() -> Self {
        Self {
            m: 0.0,
            h: Vector3::zeros(),
            i: Matrix3::zeros(),
        }
    }
}

impl Motion {
    /// `(w, v) * s`.
    #[inline]
    pub fn scale(&self, s: f64) -> Motion {
        Motion {
            w: self.w * s,
            v: self.v * s,
        }
    }
    /// Sum.
    #[inline]
    pub fn add(&self, o: &Motion) -> Motion {
        Motion {
            w: self.w + o.w,
            v: self.v + o.v,
        }
    }
    /// Motion cross product `self x m` (Featherstone eq. 2.31).
    #[inline]
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        Motion {
            w: self.w.cross(&m.w),
            v: self.w.cross(&m.v) + self.v.cross(&m.w),
        }
    }
    /// Force cross product `self x* f` (Featherstone eq. 2.32).
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            n: self.w.cross(&f.n) + self.v.cross(&f.f),
            f: self.w.cross(&f.f),
        }
    }
    /// Scalar product with a force (power).
    #[inline]
    pub fn dot(&self, f: &Force) -> f64 {
        self.w.dot(&f.n) + self.v.dot(&f.f)
    }
    /// Linear velocity of the body point at `p` (base coordinates).
    #[inline]
    pub fn linear_at(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.v + self.w.cross(p)
    }
}

impl Force {
    /// Sum.
    #[inline]
    pub fn add(&self, o: &Force) -> Force {
        Force {
            n: self.n + o.n,
            f: self.f + o.f,
        }
    }
}

impl Inertia {
    /// Spatial inertia of a body of mass `m` with CoM `c` and barycentric inertia `i_c`, all in
    /// base coordinates.
    #[inline]
    pub fn from_barycentric(m: f64, c: &Vector3<f64>, i_c: &Matrix3<f64>) -> Inertia {
        let mut i = *i_c;
        let cc = c.dot(c);
        for r in 0..3 {
            for k in 0..3 {
                i[(r, k)] -= m * c[r] * c[k];
            }
            i[(r, r)] += m * cc;
        }
        Inertia { m, h: c * m, i }
    }
    /// `I * (w, v)`: momentum (Featherstone eq. 2.63 in these coordinates).
    #[inline]
    pub fn mul(&self, m: &Motion) -> Force {
        Force {
            n: self.i * m.w + self.h.cross(&m.v),
            f: m.v * self.m - self.h.cross(&m.w),
        }
    }
    /// Sum of two inertias (a composite rigid body).
    #[inline]
    pub fn add(&self, o: &Inertia) -> Inertia {
        Inertia {
            m: self.m + o.m,
            h: self.h + o.h,
            i: self.i + o.i,
        }
    }
}

use nalgebra::{Matrix6, Vector6};

/// Writes the 3x3 block `b` into `m` at `(r, c)`.
#[inline]
fn set_block(m: &mut Matrix6<f64>, r: usize, c: usize, b: &Matrix3<f64>) {
    m.fixed_view_mut::<3, 3>(r, c).copy_from(b);
}

impl Motion {
    /// As a 6-vector `[w; v]`.
    #[inline]
    pub fn to_vector(self) -> Vector6<f64> {
        Vector6::new(self.w.x, self.w.y, self.w.z, self.v.x, self.v.y, self.v.z)
    }
    /// The matrix of `self x` (motion cross product): `[[S(w), 0], [S(v), S(w)]]`.
    pub fn cross_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let sw = self.w.cross_matrix();
        set_block(&mut m, 0, 0, &sw);
        set_block(&mut m, 3, 0, &self.v.cross_matrix());
        set_block(&mut m, 3, 3, &sw);
        m
    }
    /// The matrix of `self x*` (force cross product): `[[S(w), S(v)], [0, S(w)]]`.
    pub fn cross_force_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let sw = self.w.cross_matrix();
        set_block(&mut m, 0, 0, &sw);
        set_block(&mut m, 0, 3, &self.v.cross_matrix());
        set_block(&mut m, 3, 3, &sw);
        m
    }
}

impl Force {
    /// The matrix `F` with `F v = v x* self` for every motion `v`:
    /// `[[-S(n), -S(f)], [-S(f), 0]]` (skew-symmetric).
    pub fn bar_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let sf = -self.f.cross_matrix();
        set_block(&mut m, 0, 0, &(-self.n.cross_matrix()));
        set_block(&mut m, 0, 3, &sf);
        set_block(&mut m, 3, 0, &sf);
        m
    }
}

impl Inertia {
    /// As the 6x6 matrix `[[i, S(h)], [-S(h), m 1]]` acting on `[w; v]`.
    pub fn matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let sh = self.h.cross_matrix();
        set_block(&mut m, 0, 0, &self.i);
        set_block(&mut m, 0, 3, &sh);
        set_block(&mut m, 3, 0, &(-sh));
        set_block(&mut m, 3, 3, &(Matrix3::identity() * self.m));
        m
    }
}
