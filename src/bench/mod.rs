//! The measurement: the exact CPU oracle (and, to come, the timing protocol, error metrics and
//! reports of DESIGN section 9).

pub mod oracle;
