//! Proof files: the data types and their reader (trusted), and the writer.
