fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.152369818444827, 0.1015902173566451, 0.6799999999999999]
          orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8254023679069185, -0.5494326908710577, 0.6799999999999999]
          orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
          position: [0.7312079792417596, 0.02752867953028729, 0.6799999999999999]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.056617886268146, -0.4035449834923134, 0.08000000000000007]
          orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
    - primitive_poses:
        - orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
          position: [0.8094787901231274, -0.6334368407529363, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
          position: [0.6527862571576855, -0.3861817431770641, 0.08000000000000007]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
          position: [1.052409224479296, -0.425747597786229, 0.3800000000000001]
    - primitive_poses:
        - position: [0.8302046025652978, -0.5240987084276718, 0.3800000000000001]
          orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - id: Can9
      primitive_poses:
        - position: [0.6611144208334525, -0.3422468738179874, 0.3800000000000001]
          orientation: [0, 0, -0.09353028606843973, 0.9956164349728041]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.177720137213199, -0.3016151747637146, 0]
          orientation: [0, 0, -0.09353028606843974, 0.9956164349728041]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.09353028606843974, 0.9956164349728041]
          position: [1.177720137213199, -0.3016151747637146, 0.3]
      id: shelf_middle_bottom
    - primitive_poses:
        - orientation: [0, 0, -0.09353028606843974, 0.9956164349728041]
          position: [1.177720137213199, -0.3016151747637146, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.177720137213199, -0.3016151747637146, 0.9000000000000001]
          orientation: [0, 0, -0.09353028606843974, 0.9956164349728041]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.084599847235752, -0.7928672603516703, 0.12]
          orientation: [0, 0, -0.09353028606843974, 0.9956164349728041]
    - id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.09353028606843974, 0.9956164349728041]
          position: [1.270840427190645, 0.1896369108242413, 0.12]
robot_model_name: panda
allowed_collision_matrix:
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]