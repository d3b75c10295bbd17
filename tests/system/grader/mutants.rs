//! Mutants of `shaders/course/`: one mistake, which fails its
//! requirement alone with its sentence, and two mistakes in two
//! requirements, each found in its own.

use super::*;

macro_rules! mutant {
    ($name:ident, [$($edit:expr),+ $(,)?], [$($expect:expr),* $(,)?]) => {
        #[test]
        fn $name() {
            let report = graded(mutate(&[$($edit),+]));
            assert_verdicts(&report, &[$($expect),*]);
        }
    };
}

// One mistake: its requirement alone fails, with its sentence.

mutant!(
    blinn_half_vector_not_normalised,
    [Edit {
        files: LIT,
        from: "dot(unitaire(L + O, N), N)",
        to: "dot(L + O, N)"
    }],
    [(E3, Partial, &["half-vector-not-normalised"])]
);

mutant!(
    reflect_with_the_wrong_sign,
    [Edit {
        files: LIT,
        from: "reflect(-L, N)",
        to: "reflect(L, N)"
    }],
    [(E3, Partial, &["reflect-sign"])]
);

mutant!(
    specular_without_the_n_dot_l_test,
    [Edit {
        files: LIT,
        from: "* NdotL;\n",
        to: "* NdotL;\n    }\n    {\n",
    }],
    [(E3, Partial, &["no-specular-gate"])]
);

mutant!(
    normal_not_renormalised_after_interpolation,
    [Edit {
        files: PHONG_FS,
        from: "vec3 N = unitaire(AttribsIn.normale, vec3(0.0, 0.0, 1.0));",
        to: "vec3 N = AttribsIn.normale;",
    }],
    [(E1, Partial, &["normal-not-normalised"])]
);

mutant!(
    lights_in_world_space,
    [Edit {
        files: PHONG_VS,
        from: "(matrVisu * LightSource.position[j]).xyz - pos",
        to: "LightSource.position[j].xyz - pos",
    }],
    [(E1, Fail, &["lights-in-world-space"])]
);

mutant!(
    gouraud_normal_not_normalised,
    [Edit {
        files: &["gouraud.sommets.glsl"],
        from: "vec3 N = unitaire(matrNormale * Normal, vec3(0.0, 0.0, 1.0));",
        to: "vec3 N = matrNormale * Normal;",
    }],
    [(E2, Partial, &["normal-not-normalised"])]
);

mutant!(
    texel_replaces_the_lit_colour,
    [
        Edit {
            files: PHONG_FS,
            from: "coul * texelCoul;",
            to: "(iTexCoul != 0 ? texelCoul : coul);",
        },
        Edit {
            files: &["gouraud.fragments.glsl"],
            from: "coul *= texel;",
            to: "coul = texel;"
        },
    ],
    [
        (E7, Fail, &["texel-replaces-colour"]),
        // The bump cannot show through a texel that replaces the light.
        (E12, NotJudged, &[]),
    ]
);

mutant!(
    texture_slides_westwards,
    [Edit {
        files: FRAGMENTS,
        from: "- vec2(tempsGlissement, 0.0)",
        to: "+ vec2(tempsGlissement, 0.0)"
    }],
    [(E8, Fail, &["slide-west"])]
);

mutant!(
    dark_texels_not_discarded,
    [Edit {
        files: FRAGMENTS,
        from: "discard;",
        to: ";"
    }],
    [(E9, NotImplemented, &["no-discard"])]
);

mutant!(
    heightmap_read_at_the_tessellation_coordinate,
    [Edit {
        files: EVAL,
        from: "texture(laTextureHauteur, st)",
        to: "texture(laTextureHauteur, gl_TessCoord.xy)",
    }],
    [(E10, Partial, &["heightmap-read-elsewhere"])]
);

mutant!(
    heights_scaled_ten_times,
    [Edit {
        files: EVAL,
        from: "p.y += 5.0 * h;",
        to: "p.y += 10.0 * h;"
    }],
    [(E10, Partial, &["heights-times-ten"])]
);

mutant!(
    height_added_in_clip_space,
    [Edit {
        files: EVAL,
        from: "p.y += 5.0 * h;\n    gl_Position = matrProj * matrVisu * matrModel * p;",
        to: "gl_Position = matrProj * matrVisu * matrModel * p;\n    gl_Position.y += 5.0 * h;",
    }],
    [(E10, Partial, &["height-in-clip-space"])]
);

mutant!(
    tessellation_levels_swapped,
    [
        Edit {
            files: &["tess.ctrl.glsl"],
            from: "gl_TessLevelInner[0] = interne;\n        gl_TessLevelInner[1] = interne;",
            to: "gl_TessLevelInner[0] = externe;\n        gl_TessLevelInner[1] = externe;",
        },
        Edit {
            files: &["tess.ctrl.glsl"],
            from: "gl_TessLevelOuter[0] = externe;\n        gl_TessLevelOuter[1] = externe;\n        gl_TessLevelOuter[2] = externe;\n        gl_TessLevelOuter[3] = externe;",
            to: "gl_TessLevelOuter[0] = interne;\n        gl_TessLevelOuter[1] = interne;\n        gl_TessLevelOuter[2] = interne;\n        gl_TessLevelOuter[3] = interne;",
        },
    ],
    [(E10, Partial, &["tess-levels-swapped"])]
);

mutant!(
    bumped_normal_not_normalised,
    [Edit {
        files: PHONG_FS,
        from: "return unitaire(N + dN, N);",
        to: "return N + dN;"
    }],
    [(E11, Partial, &["bumped-normal-not-normalised"])]
);

mutant!(
    bump_added_to_the_normal_before_it_is_normalised,
    [Edit {
        files: PHONG_FS,
        from: "N = modifierNormale(N, st);",
        to: "N = modifierNormale(AttribsIn.normale, st);",
    }],
    [(E11, Partial, &["bump-before-normalising"])]
);

mutant!(
    normal_texel_multiplied_into_the_colour,
    [Edit {
        files: PHONG_FS,
        from: "texelCoul = texture(laTextureCoul, st);",
        to: "texelCoul = texture(laTextureCoul, st) \
             * (iTexNorm != 0 ? texture(laTextureNorm, st) : vec4(1.0));",
    }],
    [(E12, Partial, &["normal-texel-in-colour"])]
);

mutant!(
    direct3d_spot_edges_swapped,
    [Edit {
        files: LIT,
        from: "smoothstep(cosOuter, cosInner, cosGamma)",
        to: "smoothstep(cosInner, cosOuter, cosGamma)",
    }],
    [(E13, Partial, &["direct3d-edges-swapped"])]
);

mutant!(
    spot_angle_used_as_radians,
    [Edit {
        files: LIT,
        from: "cos(radians(LightSource.spotAngleOuverture))",
        to: "cos(LightSource.spotAngleOuverture)",
    }],
    [(E13, Fail, &["angle-as-radians"])]
);

mutant!(
    per_light_ambient_left_out_of_the_fragment_shader,
    [Edit {
        files: PHONG_FS,
        from: "vec4 coul = FrontMaterial.ambient * LightSource.ambient[j];",
        to: "vec4 coul = vec4(0.0);",
    }],
    [(E1, Partial, &["no-light-ambient"])]
);

mutant!(
    discard_by_the_mean_of_the_channels,
    [Edit {
        files: FRAGMENTS,
        from: "if (length(texel",
        to: "if (dot(vec3(1.0 / 3.0), texel",
    }],
    [(E9, Partial, &["discard-by-mean"])]
);

// Two mistakes in two requirements: each found in its own, nothing else
// fails.

mutant!(
    half_vector_and_westward_slide,
    [
        Edit {
            files: LIT,
            from: "dot(unitaire(L + O, N), N)",
            to: "dot(L + O, N)"
        },
        Edit {
            files: FRAGMENTS,
            from: "- vec2(tempsGlissement, 0.0)",
            to: "+ vec2(tempsGlissement, 0.0)"
        },
    ],
    [
        (E3, Partial, &["half-vector-not-normalised"]),
        (E8, Fail, &["slide-west"]),
    ]
);

mutant!(
    no_per_light_ambient_and_direct3d_edges_swapped,
    [
        Edit {
            files: PHONG_FS,
            from: "vec4 coul = FrontMaterial.ambient * LightSource.ambient[j];",
            to: "vec4 coul = vec4(0.0);",
        },
        Edit {
            files: LIT,
            from: "smoothstep(cosOuter, cosInner, cosGamma)",
            to: "smoothstep(cosInner, cosOuter, cosGamma)",
        },
    ],
    [
        (E1, Partial, &["no-light-ambient"]),
        (E13, Partial, &["direct3d-edges-swapped"]),
    ]
);

mutant!(
    lights_in_world_space_and_heights_ten_times,
    [
        Edit {
            files: PHONG_VS,
            from: "(matrVisu * LightSource.position[j]).xyz - pos",
            to: "LightSource.position[j].xyz - pos",
        },
        Edit {
            files: EVAL,
            from: "p.y += 5.0 * h;",
            to: "p.y += 10.0 * h;"
        },
    ],
    [
        (E1, Fail, &["lights-in-world-space"]),
        (E10, Partial, &["heights-times-ten"]),
    ]
);

mutant!(
    discard_by_the_mean_and_bumped_normal_not_normalised,
    [
        Edit {
            files: FRAGMENTS,
            from: "if (length(texel",
            to: "if (dot(vec3(1.0 / 3.0), texel",
        },
        Edit {
            files: PHONG_FS,
            from: "return unitaire(N + dN, N);",
            to: "return N + dN;"
        },
    ],
    [
        (E9, Partial, &["discard-by-mean"]),
        (E11, Partial, &["bumped-normal-not-normalised"]),
    ]
);

mutant!(
    light_normalised_per_vertex_and_angle_as_radians,
    [
        Edit {
            files: PHONG_VS,
            from: "AttribsOut.lumiDir[j] = (matrVisu * LightSource.position[j]).xyz - pos;",
            to: "AttribsOut.lumiDir[j] = normalize((matrVisu * LightSource.position[j]).xyz - pos);",
        },
        Edit {
            files: LIT,
            from: "cos(radians(LightSource.spotAngleOuverture))",
            to: "cos(LightSource.spotAngleOuverture)",
        },
    ],
    [
        (E1, Partial, &["light-normalised-per-vertex"]),
        (E13, Fail, &["angle-as-radians"]),
    ]
);
