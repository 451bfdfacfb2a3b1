//! Variety: a map of distinct motions for one creature. Quality-diversity
//! search (MAP-Elites) next to NEAT's generations: a grid over two or three
//! behaviour measures ([`MapSpec`]), the best genome of every cell
//! ([`Archive`]), the run that fills it ([`MapRun`]) and the NEAT run's
//! by-product archive it is measured against ([`byproduct_archive`]), and
//! the variety pack an animator takes from it ([`open_pack`], [`export_pack`]).

mod archive;
mod map_file;
mod map_run;
mod map_spec;
mod map_svg;
mod variety_pack;

pub use archive::{Archive, Elite, MapFigures, DISTINCT_DISTANCE};
pub use map_file::{
    CellEntry, IterationEntry, MapFile, MAP_FORMAT, MAP_VERSION, MAX_MAP_FILE_BYTES,
};
pub use map_run::{
    byproduct_archive, IterationReport, MapError, MapRun, MapState, Scored, FOCUS_POOL, FOCUS_SHARE,
};
pub use map_spec::{MapAxis, MapSpec, Measure, MEASURE_NAMES};
pub use map_svg::map_svg;
pub use variety_pack::{
    export_pack, open_pack, pack_cells, PackElite, MAX_PACK_CLIPS, MAX_PACK_PREFIX_CHARS,
};
