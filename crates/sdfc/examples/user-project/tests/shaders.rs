//! The generated shaders are the reviewed ones: a change in a scene, or in sdfc, shows up as
//! a snapshot diff (`cargo insta review` accepts it).

#[test]
fn the_ball_shader_is_the_reviewed_one() {
    insta::assert_snapshot!("ball_wgsl", user_shaders::BALL_WGSL);
}
