# proofs
