//! A drawn RGB bitmap written as a small PNG: with at most 256 distinct colours (a figure's
//! white ground, black text with its grey edges, a few curve colours) as an indexed image
//! (one byte a pixel), else as RGB; both with the best deflate level. Reads the pixels;
//! writes the file.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

/// Writes `rgb` (`width` x `height` pixels, 3 bytes each, row by row) to `path`.
pub fn write_png(path: &Path, (width, height): (u32, u32), rgb: &[u8]) -> Result<(), String> {
    let file = File::create(path).map_err(|e| e.to_string())?;
    let mut encoder = png::Encoder::new(BufWriter::new(file), width, height);
    encoder.set_compression(png::Compression::Best);
    encoder.set_filter(png::FilterType::Paeth);
    encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    encoder.set_depth(png::BitDepth::Eight);
    let data = match palette(rgb) {
        Some((colours, indices)) => {
            encoder.set_color(png::ColorType::Indexed);
            encoder.set_palette(colours);
            indices
        }
        None => {
            encoder.set_color(png::ColorType::Rgb);
            rgb.to_vec()
        }
    };
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(&data).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())
}

/// The palette (RGB triples) and one index per pixel, when there are at most 256 colours.
fn palette(rgb: &[u8]) -> Option<(Vec<u8>, Vec<u8>)> {
    let mut index: BTreeMap<[u8; 3], u8> = BTreeMap::new();
    let mut colours = Vec::new();
    let mut indices = Vec::with_capacity(rgb.len() / 3);
    for pixel in rgb.chunks_exact(3) {
        let key = [pixel[0], pixel[1], pixel[2]];
        let i = match index.get(&key) {
            Some(&i) => i,
            None => {
                let i = u8::try_from(index.len()).ok()?;
                index.insert(key, i);
                colours.extend_from_slice(&key);
                i
            }
        };
        indices.push(i);
    }
    Some((colours, indices))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn few_colours_make_a_palette_and_many_do_not() {
        let two = [255, 255, 255, 0, 0, 0, 255, 255, 255];
        let (colours, indices) = palette(&two).unwrap();
        assert_eq!(colours, vec![255, 255, 255, 0, 0, 0]);
        assert_eq!(indices, vec![0, 1, 0]);
        let many: Vec<u8> = (0..300u32)
            .flat_map(|i| [i as u8, (i >> 8) as u8, 7])
            .collect();
        assert!(palette(&many).is_none());
    }

    #[test]
    fn a_written_png_reads_back_with_its_pixels() {
        let dir = std::env::temp_dir().join(format!("hydrosim-png-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.png");
        let rgb = [10, 20, 30, 255, 255, 255, 10, 20, 30, 0, 0, 0];
        write_png(&path, (2, 2), &rgb).unwrap();
        let decoder = png::Decoder::new(File::open(&path).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let info = reader.info();
        assert_eq!((info.width, info.height), (2, 2));
        assert_eq!(info.color_type, png::ColorType::Indexed);
        let palette = info.palette.clone().unwrap().into_owned();
        let mut buf = vec![0; reader.output_buffer_size()];
        reader.next_frame(&mut buf).unwrap();
        // 8-bit indices, each row padded to a byte: 2 pixels a row.
        let pixel = |i: usize| &palette[3 * buf[i] as usize..3 * buf[i] as usize + 3];
        assert_eq!(pixel(0), &[10, 20, 30]);
        assert_eq!(pixel(1), &[255, 255, 255]);
        assert_eq!(pixel(3), &[0, 0, 0]);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
