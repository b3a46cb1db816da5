fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
          position: [1.207697015028731, -0.3052408762393831, 0.6799999999999999]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.011940502659739, -0.3840756739806013, 0.6799999999999999]
          orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
    - primitive_poses:
        - position: [0.8061953642436914, -0.2910095498887444, 0.6799999999999999]
          orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.174999141921833, 0.2574786111633427, 0.08000000000000007]
          orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
          position: [1.01279934016896, -0.398855980986232, 0.08000000000000007]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
          position: [0.796940578517657, -0.1317377751543342, 0.08000000000000007]
    - primitive_poses:
        - position: [1.184214237286247, 0.09888989431080553, 0.3800000000000001]
          orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.986743038089344, 0.04956428481873625, 0.3800000000000001]
          orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.02901673334552645, 0.9995789259412958]
          position: [0.7781236840053981, 0.1920947016502729, 0.3800000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.02901673334552646, 0.9995789259412958]
          position: [1.287740794089293, 0.04110192393994697, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.287740794089293, 0.04110192393994697, 0.3]
          orientation: [0, 0, 0.02901673334552646, 0.9995789259412958]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.02901673334552646, 0.9995789259412958]
          position: [1.287740794089293, 0.04110192393994697, 0.6000000000000001]
    - primitive_poses:
        - position: [1.287740794089293, 0.04110192393994697, 0.9000000000000001]
          orientation: [0, 0, 0.02901673334552646, 0.9995789259412958]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.02901673334552646, 0.9995789259412958]
          position: [1.316745309241139, -0.4580561052460076, 0.12]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.02901673334552646, 0.9995789259412958]
          position: [1.258736278937446, 0.5402599531259016, 0.12]
robot_model_name: panda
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
name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]