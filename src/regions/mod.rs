//! Maximal independent contact regions (8-D boxes) by an 18-variable exact LP, and the
//! planning pipeline over all face quadruples.
