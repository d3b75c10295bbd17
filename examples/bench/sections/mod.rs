//! The bench's sections, one module each, run in the order of
//! [`crate::SECTIONS`].

mod budgets;
mod bump;
mod density;
mod filtering;
mod msaa;
mod scaling;
mod specular;
mod tessellation;
mod window;

pub use budgets::budgets;
pub use bump::bump;
pub use density::density;
pub use filtering::filtering;
pub use msaa::msaa;
pub use scaling::{entities, lights, resolution};
pub use specular::specular;
pub use tessellation::tessellation;
pub use window::window;
