//! What Moorlab's page shows, as data with no GPU or browser types: what
//! the bindings (`crates/web`) draw and display, built and tested natively.
//!
//! - [`scene`]: the sea, seabed, buoy and lines as coloured triangles, the
//!   view, and the view's policy (extent, tension scale, plot window);
//! - [`arrows`]: force arrows in the view's pixels;
//! - [`tracers`]: water particles carried by the flow;
//! - [`events`]: the captions' events (slack, snap, lift-off, touchdown,
//!   break) found in the results as they grow;
//! - [`plots`]: what each plot shows (titles, units, curves) of a run, a
//!   pinned run, a sweep and the static curves;
//! - [`i18n`]: the page's languages, each a catalogue of translations of
//!   the English strings.
//!
//! A crate of its own so that the page's build can make it small (none of
//! it is in the solver's loop) while the solver's crate is built for speed
//! (the `wasm-release` profile in the workspace's Cargo.toml).

// A function fits on a screen: clippy.toml sets the limit.
#![cfg_attr(not(test), warn(clippy::too_many_lines))]

pub mod arrows;
pub mod events;
pub mod i18n;
pub mod plots;
pub mod scene;
pub mod tracers;
