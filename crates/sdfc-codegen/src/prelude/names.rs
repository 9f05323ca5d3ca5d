//! Typed references to prelude items: the generator names what it calls by these, and a test
//! checks every one against the `// @item` names and `@tag`s of both preludes.

use sdfc_ir::Accel;

/// Declares [`Name`] from `Variant = "item_name"` rows, with the list of all of them.
macro_rules! names {
    ($($(#[$doc:meta])* $variant:ident = $text:literal,)*) => {
        /// A prelude item the generated code refers to.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Name {
            $($(#[$doc])* $variant,)*
        }

        impl Name {
            /// Every name, in prelude order.
            pub const ALL: &[Name] = &[$(Name::$variant,)*];

            /// The item's name in the prelude and in shader source.
            pub fn as_str(self) -> &'static str {
                match self {
                    $(Name::$variant => $text,)*
                }
            }
        }
    };
}

names! {
    /// The `Sample` struct and its constructor.
    Sample = "Sample",
    /// The footprint step across, read by the filtered textures.
    FootprintX = "FOOTPRINT_X",
    /// The footprint step down.
    FootprintY = "FOOTPRINT_Y",
    /// Sphere of radius r.
    SdSphere = "sd_sphere",
    /// Exact box of half-extents h.
    SdBox = "sd_box",
    /// The cheap (non-Euclidean) box.
    SdCheapBox = "sd_cheap_box",
    /// Box with rounded edges.
    SdRoundBox = "sd_round_box",
    /// Plane with normal n at offset d.
    SdPlane = "sd_plane",
    /// Torus around y.
    SdTorus = "sd_torus",
    /// Capped cylinder along y.
    SdCylinder = "sd_cylinder",
    /// Capsule along y.
    SdCapsule = "sd_capsule",
    /// Ellipsoid bound.
    SdEllipsoid = "sd_ellipsoid",
    /// Exact regular octahedron.
    SdOctahedron = "sd_octahedron",
    /// Exact hexagonal prism along y.
    SdHexPrism = "sd_hex_prism",
    /// Exact capsule between two points.
    SdSegment = "sd_segment",
    /// Exact capped cylinder between two points.
    SdCylinderBetween = "sd_cylinder_between",
    /// Exact capped cone (frustum) along y.
    SdCappedCone = "sd_capped_cone",
    /// Exact cone along y, tip at the origin.
    SdCone = "sd_cone",
    /// Exact round cone along y.
    SdRoundCone = "sd_round_cone",
    /// Exact box frame.
    SdBoxFrame = "sd_box_frame",
    /// Exact equilateral triangular prism along y.
    SdTriPrism = "sd_tri_prism",
    /// Exact torus arc around y.
    SdCappedTorus = "sd_capped_torus",
    /// Exact chain link along y.
    SdLink = "sd_link",
    /// Exact pyramid along y.
    SdPyramid = "sd_pyramid",
    /// Gyroid lattice bound.
    SdGyroid = "sd_gyroid",
    // 2D shapes.
    /// Exact disc in the xy plane.
    SdCircle = "sd_circle",
    /// Exact rectangle in the xy plane.
    SdRect = "sd_rect",
    /// Exact rounded rectangle in the xy plane.
    SdRoundRect = "sd_round_rect",
    /// Where a polygon's unrolled fold starts.
    PolygonStart = "polygon_start",
    /// One edge of a polygon's fold.
    PolygonEdge = "polygon_edge",
    /// A polygon's signed distance from its fold.
    PolygonEnd = "polygon_end",
    /// Exact star in the xy plane.
    SdStar = "sd_star",
    /// Exact arc in the xy plane.
    SdArc = "sd_arc",
    /// A 2D distance extruded along z.
    OpExtrude = "op_extrude",
    /// Polynomial smooth minimum and its blend factor.
    SmoothMin = "smooth_min",
    /// Cubic smooth minimum and its blend factor.
    SmoothMinCubic = "smooth_min_cubic",
    /// Exponential smooth minimum and its blend factor.
    SmoothMinExp = "smooth_min_exp",
    /// Two samples blended by a given smooth minimum.
    SampleBlend = "sample_blend",
    /// Exactly one of two shapes.
    OpXor = "op_xor",
    /// hg_sdf's chamfered union.
    OpUnionChamfer = "op_union_chamfer",
    /// hg_sdf's chamfered intersection.
    OpIntersectionChamfer = "op_intersection_chamfer",
    /// hg_sdf's chamfered difference.
    OpDifferenceChamfer = "op_difference_chamfer",
    /// hg_sdf's stairs union.
    OpUnionStairs = "op_union_stairs",
    /// hg_sdf's columns union.
    OpUnionColumns = "op_union_columns",
    /// hg_sdf's groove.
    OpGroove = "op_groove",
    /// hg_sdf's tongue.
    OpTongue = "op_tongue",
    /// hg_sdf's pipe.
    OpPipe = "op_pipe",
    /// hg_sdf's engraving.
    OpEngrave = "op_engrave",
    /// GLSL-style modulo.
    ModF = "mod_f",
    /// Infinite repetition along one axis.
    RepeatAxis = "repeat_axis",
    /// Limited repetition along one axis.
    RepeatLimitedAxis = "repeat_limited_axis",
    /// The neighbouring cell's coordinate for infinite repetition.
    RepeatNear = "repeat_near",
    /// The neighbouring cell's coordinate for limited repetition.
    RepeatLimitedNear = "repeat_limited_near",
    /// The nearer of two cell points.
    NearerPoint = "nearer_point",
    /// 2-D rotation.
    Rotate2d = "rotate_2d",
    /// A corrected warp's distance bound.
    WarpBound = "warp_bound",
    /// The point an elongation's child sees.
    ElongatePoint = "elongate_point",
    /// An elongation's distance from its child's.
    ElongateDistance = "elongate_distance",
    /// A point folded across a plane.
    MirrorPlane = "mirror_plane",
    /// Mirrored repetition along one axis.
    RepeatMirroredAxis = "repeat_mirrored_axis",
    /// A point turned into polar repetition's sector.
    PolarFold = "polar_fold",
    /// The neighbouring sector's point for polar repetition.
    PolarNear = "polar_near",
    /// A baked grid's field and its nearest instance's material code.
    GridNearest = "grid_nearest",
    /// A baked grid's field.
    GridDistance = "grid_distance",
    /// Union of two samples.
    SampleUnion = "sample_union",
    /// Intersection of two samples.
    SampleIntersection = "sample_intersection",
    /// Difference of two samples.
    SampleDifference = "sample_difference",
    /// Smooth operations on samples.
    SampleSmooth = "sample_smooth",
    /// A sample with its distance replaced.
    WithDistance = "with_distance",
    /// The distance-bands texture.
    DistanceBands = "distance_bands",
    /// The distance-bands texture averaged over a footprint in distance.
    DistanceBandsFiltered = "distance_bands_filtered",
    /// The checker texture.
    Checker = "checker",
    /// The checker texture averaged over the pixel footprint.
    CheckerFiltered = "checker_filtered",
    /// The sky background.
    Sky = "sky",
    /// The part of a ray inside a box.
    BoxSpan = "box_span",
    /// The least field over distance along a ray beyond a floor box.
    BoxFloor = "box_floor",
    /// The lesser of a running floor and a plane's.
    PlaneFloor = "plane_floor",
    /// The span of a scene with no bound.
    EmptySpan = "empty_span",
    /// The nearer of a running hit and a plane's hit.
    PlaneHit = "plane_hit",
    /// Exponential fog.
    ApplyFog = "apply_fog",
    /// One side of the pixel footprint on a surface.
    SurfaceStep = "surface_step",
    /// Reinhard's tone curve.
    TonemapReinhard = "tonemap_reinhard",
    /// The ACES filmic fit.
    TonemapAces = "tonemap_aces",
    /// The sRGB transfer curve.
    SrgbEncode = "srgb_encode",
    /// The statistics hook counting shadow-ray steps.
    CountShadowStep = "count_shadow_step",
    /// The shadow ray of every kind.
    ShadowRay = "shadow_ray",
    /// Diffuse plus Blinn-Phong specular.
    BlinnPhong = "blinn_phong",
    /// A spot light's cone.
    SpotCone = "spot_cone",
    /// The hemisphere light of the sky.
    SkyLight = "sky_light",
    /// Ambient occlusion from five taps along the normal.
    AmbientOcclusion = "ambient_occlusion",
    /// The per-pixel entry.
    ShadePixel = "shade_pixel",
    /// The primary ray's step count.
    PixelSteps = "pixel_steps",
    /// The mirror bounce mixed into a colour.
    Mirror = "mirror_bounce",
}

/// A prelude item's form where it has several (`// @item NAME @TAG`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variant {
    /// Plain sphere tracing.
    Naive,
    /// Over-relaxed, clipped, cone-tested marching.
    Fast,
    /// Normals from six central differences.
    Central,
    /// Normals from four tetrahedral samples.
    Tetra,
    /// The statistics hook does nothing.
    Uncounted,
    /// The statistics hook counts shadow-ray steps.
    Counted,
    /// The pixel as it always was: no finishing settings.
    Plain,
    /// The pixel with the scene's finishing settings (fog, ...).
    Finished,
}

impl Variant {
    /// Every variant.
    pub const ALL: [Variant; 8] = [
        Variant::Naive,
        Variant::Fast,
        Variant::Central,
        Variant::Tetra,
        Variant::Uncounted,
        Variant::Counted,
        Variant::Plain,
        Variant::Finished,
    ];

    /// The `@tag` in the prelude.
    pub fn tag(self) -> &'static str {
        match self {
            Variant::Naive => "naive",
            Variant::Fast => "fast",
            Variant::Central => "central",
            Variant::Tetra => "tetra",
            Variant::Uncounted => "uncounted",
            Variant::Counted => "counted",
            Variant::Plain => "plain",
            Variant::Finished => "finished",
        }
    }

    /// The variants a program's accelerations select, one of each pair; `counted` picks the
    /// step-statistics form of the statistics hook, `finished` the pixel of a scene with
    /// finishing settings.
    pub fn select(accel: &Accel, counted: bool, finished: bool) -> [Variant; 4] {
        [
            if accel.fast_march() {
                Variant::Fast
            } else {
                Variant::Naive
            },
            if accel.tetra {
                Variant::Tetra
            } else {
                Variant::Central
            },
            if counted {
                Variant::Counted
            } else {
                Variant::Uncounted
            },
            if finished {
                Variant::Finished
            } else {
                Variant::Plain
            },
        ]
    }
}

/// The kinds of shadow `shadow_ray` traces, named by constants its prelude text defines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShadowKind {
    /// All or nothing.
    Hard,
    /// The lecture's soft shadow.
    Soft,
    /// The 2018 soft shadow.
    SoftImproved,
}

impl ShadowKind {
    /// Every kind.
    pub const ALL: [ShadowKind; 3] = [ShadowKind::Hard, ShadowKind::Soft, ShadowKind::SoftImproved];

    /// The constant that names it in shader source.
    pub fn constant(self) -> &'static str {
        match self {
            ShadowKind::Hard => "SHADOW_HARD",
            ShadowKind::Soft => "SHADOW_SOFT",
            ShadowKind::SoftImproved => "SHADOW_SOFT_IMPROVED",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prelude::items;
    use crate::print::Lang;

    #[test]
    fn every_name_is_a_prelude_item_of_both_languages() {
        for lang in [Lang::Wgsl, Lang::Glsl] {
            let mut last = 0;
            for name in Name::ALL {
                let at = items(lang)
                    .iter()
                    .position(|i| i.name == name.as_str())
                    .unwrap_or_else(|| {
                        panic!(
                            "{name:?} names `{}`, which the {lang:?} prelude lacks",
                            name.as_str()
                        )
                    });
                assert!(at >= last, "{name:?} is out of prelude order");
                last = at;
            }
        }
    }

    #[test]
    fn every_tag_is_a_variant_and_every_variant_a_tag() {
        for lang in [Lang::Wgsl, Lang::Glsl] {
            let tags: Vec<&str> = items(lang).iter().flat_map(|i| i.tags()).collect();
            for t in &tags {
                assert!(
                    Variant::ALL.iter().any(|v| v.tag() == *t),
                    "the {lang:?} prelude's tag @{t} is no Variant"
                );
            }
            for v in Variant::ALL {
                assert!(tags.contains(&v.tag()), "{v:?} tags no {lang:?} item");
            }
        }
    }

    #[test]
    fn shadow_kinds_are_constants_of_the_shadow_ray() {
        for lang in [Lang::Wgsl, Lang::Glsl] {
            let item = items(lang)
                .iter()
                .find(|i| i.name == Name::ShadowRay.as_str())
                .expect("shadow_ray is an item");
            let mut values = vec![];
            for kind in ShadowKind::ALL {
                let line = item
                    .text
                    .lines()
                    .find(|l| l.starts_with("const") && l.contains(kind.constant()))
                    .unwrap_or_else(|| panic!("{lang:?} defines no {}", kind.constant()));
                let value = line
                    .rsplit('=')
                    .next()
                    .unwrap_or_default()
                    .trim()
                    .to_string();
                assert!(
                    !values.contains(&value),
                    "two kinds are {value} in {lang:?}"
                );
                values.push(value);
            }
        }
    }
}
