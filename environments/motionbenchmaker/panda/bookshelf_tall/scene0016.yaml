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
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
          position: [-0.07832472463926288, -1.293978135922695, 0.6799999999999999]
      id: Can1
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
          position: [0.38801131931947, -0.951015893526414, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.01065530731942096, -0.8580501903592193, 0.6799999999999999]
          orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
          position: [0.1941220940195755, -1.215237613952252, 0.08000000000000007]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3975519154219984, -0.9482585424928424, 0.08000000000000007]
          orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
    - primitive_poses:
        - position: [0.1782171258367494, -0.8034637061207401, 0.08000000000000007]
          orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
          position: [0.3952300372609402, -1.157114914993317, 0.3800000000000001]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5773505523500087, -0.8962944983135861, 0.3800000000000001]
          orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
    - primitive_poses:
        - orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
          position: [0.2332496871978746, -0.7875586108501227, 0.3800000000000001]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
          position: [0.3158132384493122, -1.284160018823306, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3158132384493122, -1.284160018823306, 0.3]
          orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
    - primitive_poses:
        - position: [0.3158132384493122, -1.284160018823306, 0.6000000000000001]
          orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.3158132384493122, -1.284160018823306, 0.9000000000000001]
          orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
          position: [-0.1645280248594999, -1.422984623137147, 0.12]
    - primitive_poses:
        - position: [0.7961545017581243, -1.145335414509466, 0.12]
          orientation: [0, 0, -0.6009786981966661, 0.7992650400923592]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
name: ""