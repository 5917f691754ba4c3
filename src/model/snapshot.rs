//! The serialized-state blob (fmi2SerializeFMUstate): a framed, checksummed encoding of any
//! serde value, bit-exact for doubles.
//!
//! Layout (little endian):
//! `MAGIC` (8 bytes) | format version u32 | payload length u64 | payload (bincode 1) | CRC-32 u32
//! over everything before it. Truncated, corrupted or other-version blobs are refused with a
//! message saying which check failed.

use serde::de::DeserializeOwned;
use serde::Serialize;

/// First 8 bytes of every blob.
pub const MAGIC: [u8; 8] = *b"RWSTATE\0";
/// Bump when the layout of the serialized state changes.
pub const FORMAT_VERSION: u32 = 5;
const HEADER: usize = 8 + 4 + 8;
const TRAILER: usize = 4;

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF), by
/// `crc32fast` (table-driven or SIMD, the same value as the bit-by-bit definition).
pub fn crc32(data: &[u8]) -> u32 {
    crc32fast::hash(data)
}

/// Encodes a value into a framed blob.
pub fn encode<T: Serialize>(value: &T) -> Result<Vec<u8>, String> {
    let payload =
        bincode::serialize(value).map_err(|e| format!("state serialization failed: {e}"))?;
    let mut out = Vec::with_capacity(HEADER + payload.len() + TRAILER);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    Ok(out)
}

/// Decodes a blob made by [`encode`], checking magic, version, length and checksum first.
pub fn decode<T: DeserializeOwned>(blob: &[u8]) -> Result<T, String> {
    if blob.len() < HEADER + TRAILER {
        return Err(format!(
            "serialized state too short: {} bytes, at least {} expected",
            blob.len(),
            HEADER + TRAILER
        ));
    }
    if blob[..8] != MAGIC {
        return Err("serialized state has a wrong magic: not a RailWear state".to_string());
    }
    let version = u32::from_le_bytes(blob[8..12].try_into().expect("4 bytes"));
    if version != FORMAT_VERSION {
        return Err(format!("serialized state has format version {version}, this FMU reads version {FORMAT_VERSION}"));
    }
    let len = u64::from_le_bytes(blob[12..20].try_into().expect("8 bytes"));
    let expected = (HEADER + TRAILER) as u64 + len;
    if blob.len() as u64 != expected {
        return Err(format!(
            "serialized state is {} bytes, its header announces {expected}",
            blob.len()
        ));
    }
    let body = blob.len() - TRAILER;
    let stored = u32::from_le_bytes(blob[body..].try_into().expect("4 bytes"));
    let actual = crc32(&blob[..body]);
    if stored != actual {
        return Err(format!(
            "serialized state is corrupted: checksum {actual:08x}, stored {stored:08x}"
        ));
    }
    bincode::deserialize(&blob[HEADER..body])
        .map_err(|e| format!("serialized state cannot be decoded: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Model, Params};

    /// The bit-by-bit definition the blobs were checksummed with before `crc32fast`.
    fn crc32_bitwise(data: &[u8]) -> u32 {
        let mut crc = 0xFFFF_FFFFu32;
        for &byte in data {
            crc ^= byte as u32;
            for _ in 0..8 {
                let mask = (crc & 1).wrapping_neg();
                crc = (crc >> 1) ^ (0xEDB8_8320 & mask);
            }
        }
        !crc
    }

    #[test]
    fn crc32_check_value() {
        // The standard check value of CRC-32/ISO-HDLC for "123456789".
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
    }

    /// `crc32fast` gives the bit-by-bit CRC on a real blob and on every length 0..=300 of
    /// pseudo-random bytes (its SIMD and tail paths), so blobs stay readable across versions.
    #[test]
    fn crc32_equals_the_bitwise_definition() {
        let blob = encode(&Model::new(Params::default())).unwrap();
        assert_eq!(crc32(&blob), crc32_bitwise(&blob));
        let mut x = 0x2545_F491_4F6C_DD1Du64;
        let bytes: Vec<u8> = (0..300)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 24) as u8
            })
            .collect();
        for n in 0..=bytes.len() {
            assert_eq!(crc32(&bytes[..n]), crc32_bitwise(&bytes[..n]), "length {n}");
        }
    }

    #[test]
    fn model_round_trips_bit_exact() {
        let mut m = Model::new(crate::model::reduced_params(100.0));
        m.params.speed = 27.0 + 0.1 + 0.2; // not representable exactly: tests the bits.
        m.initialize().unwrap();
        for i in 0..7 {
            m.do_step(i as f64 * 0.013, 0.013).unwrap();
        }
        assert!(m.run.state().is_some(), "the coupled run's state is in the blob");
        let blob = encode(&m).unwrap();
        let back: Model = decode(&blob).unwrap();
        assert_eq!(back, m);
        assert_eq!(back.position.to_bits(), m.position.to_bits());
        assert_eq!(encode(&back).unwrap(), blob);
    }

    #[test]
    fn every_damaged_blob_is_refused() {
        let blob = encode(&Model::new(Params::default())).unwrap();
        for n in 0..blob.len() {
            assert!(decode::<Model>(&blob[..n]).is_err(), "truncated to {n}");
        }
        for i in 0..blob.len() {
            let mut b = blob.clone();
            b[i] ^= 0x10;
            assert!(decode::<Model>(&b).is_err(), "flipped byte {i}");
        }
        let mut b = blob.clone();
        b[8] = 7;
        let e = decode::<Model>(&b).unwrap_err();
        assert!(e.contains("version 7"), "{e}");
        let mut longer = blob.clone();
        longer.push(0);
        assert!(decode::<Model>(&longer).is_err());
    }
}
