name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
          position: [0.4031605711106329, 1.04236239924815, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitive_poses:
        - position: [0.6004500179887058, 0.7099581593859831, 0.6799999999999999]
          orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.1605824405135627, 0.7184999233377175, 0.6799999999999999]
          orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4145024329961371, 1.036293310565345, 0.08000000000000007]
          orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
          position: [0.6003183025136365, 0.7100286410147635, 0.08000000000000007]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
          position: [0.1775936361697956, 0.7093971449684818, 0.08000000000000007]
    - id: Can7
      primitive_poses:
        - position: [0.2569749478942748, 1.120587078794383, 0.3800000000000001]
          orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
          position: [0.04134332009763447, 1.009139031707138, 0.3800000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2384984769746236, 0.6768066511158763, 0.3800000000000001]
          orientation: [0, 0, 0.5139046382210664, 0.8578473190579281]
      id: Can9
    - primitive_poses:
        - orientation: [0, 0, 0.5139046382210665, 0.8578473190579281]
          position: [0.5729281843925863, 1.064935696013908, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5729281843925863, 1.064935696013908, 0.3]
          orientation: [0, 0, 0.5139046382210665, 0.8578473190579281]
    - id: shelf_middle_top
      primitive_poses:
        - position: [0.5729281843925863, 1.064935696013908, 0.6000000000000001]
          orientation: [0, 0, 0.5139046382210665, 0.8578473190579281]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.5139046382210665, 0.8578473190579281]
          position: [0.5729281843925863, 1.064935696013908, 0.9000000000000001]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
      primitive_poses:
        - position: [1.013779900541963, 0.8290336731990338, 0.12]
          orientation: [0, 0, 0.5139046382210665, 0.8578473190579281]
    - primitive_poses:
        - position: [0.13207646824321, 1.300837718828783, 0.12]
          orientation: [0, 0, 0.5139046382210665, 0.8578473190579281]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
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
robot_model_name: panda