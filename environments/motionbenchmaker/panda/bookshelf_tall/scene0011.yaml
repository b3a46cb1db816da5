world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.097938496042435, -0.5434298672156064, 0.6799999999999999]
          orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
    - primitive_poses:
        - orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
          position: [0.6084792748725614, -0.7169359327399409, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
          position: [0.4717679054151176, -0.570919259552974, 0.6799999999999999]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5791158667236167, -1.013384897758193, 0.08000000000000007]
          orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
          position: [0.531719151027471, -0.7864660655975513, 0.08000000000000007]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
          position: [0.4680396197503583, -0.5742963801804105, 0.08000000000000007]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
          position: [1.052854268489732, -0.5842676378508951, 0.3800000000000001]
    - primitive_poses:
        - position: [0.9083418656844745, -0.4453172232618798, 0.3800000000000001]
          orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.4053760031721144, 0.914150040229831]
          position: [0.4517379649961716, -0.5890625916464697, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4053760031721143, 0.9141500402298312]
          position: [0.8643839242893971, -0.8899117105300496, 0]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.8643839242893971, -0.8899117105300496, 0.3]
          orientation: [0, 0, -0.4053760031721143, 0.9141500402298312]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4053760031721143, 0.9141500402298312]
          position: [0.8643839242893971, -0.8899117105300496, 0.6000000000000001]
    - primitive_poses:
        - position: [0.8643839242893971, -0.8899117105300496, 0.9000000000000001]
          orientation: [0, 0, -0.4053760031721143, 0.9141500402298312]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.4938094346814008, -1.225582006582251, 0.12]
          orientation: [0, 0, -0.4053760031721143, 0.9141500402298312]
    - primitive_poses:
        - orientation: [0, 0, -0.4053760031721143, 0.9141500402298312]
          position: [1.234958413897394, -0.5542414144778477, 0.12]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
name: ""
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]