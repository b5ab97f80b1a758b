//! The numeric engine: integrates a sorted system with diffsol, handles time and state
//! events, delays, and streams results.
