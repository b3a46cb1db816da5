fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
          position: [0.2210999075455924, 1.322626491425121, 0.6799999999999999]
    - primitive_poses:
        - position: [0.8971766693409366, 0.8049129186974866, 0.6799999999999999]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
          position: [0.3137583562555316, 0.8442659501831027, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
          position: [0.6718232666477454, 1.123274436699223, 0.08000000000000007]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
          position: [0.4742264113883201, 0.9919811086791667, 0.08000000000000007]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7160331872179491, 0.6663423691274876, 0.08000000000000007]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
          position: [0.194177036508099, 1.334534304836736, 0.3800000000000001]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6910367287642281, 0.896087294032508, 0.3800000000000001]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
    - primitive_poses:
        - position: [0.2035607123752722, 0.8930056622256364, 0.3800000000000001]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.6242659023290843, 1.253653330039597, 0]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
    - primitive_poses:
        - position: [0.6242659023290843, 1.253653330039597, 0.3]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.6242659023290843, 1.253653330039597, 0.6000000000000001]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
    - primitive_poses:
        - position: [0.6242659023290843, 1.253653330039597, 0.9000000000000001]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
          position: [1.081535955925819, 1.051405714272095, 0.12]
      id: side_left
    - primitive_poses:
        - position: [0.1669958487323496, 1.4559009458071, 0.12]
          orientation: [0, 0, 0.5456669169305551, 0.8380021573764012]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
name: ""