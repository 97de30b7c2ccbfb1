//! lidarfuse integration tests: one binary, one module per topic. Real captures come from
//! `../shared/data/real/` (each folder's SOURCE.md gives the reference values used here).

mod util;

mod bags;
mod capture_faults;
mod capture_robustness;
mod cli;
mod containers;
mod copc_output;
mod decode_real;
mod decode_synthetic;
mod fleet;
mod gnss_formats;
mod gnss_real;
mod gnss_synthetic;
mod las_output;
mod layout;
mod live;
mod process;
mod report_page;
mod sim_capture;
mod sim_eval;
mod sim_logs;
mod suite;
mod trajectories;
mod transactions;
