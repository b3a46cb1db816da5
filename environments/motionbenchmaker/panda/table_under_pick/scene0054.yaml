world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.8768353678724872, -0.1491174419747927, 0.3692553372973262]
          orientation: [0, 0, -0.1738486986309247, 0.9847723747061216]
    - id: Cube
      primitive_poses:
        - position: [0.9394944992385545, 0.3177745357552668, 0.4192553372973262]
          orientation: [0, 0, -0.7575429468514943, 0.6527853274052305]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - position: [1.471221393258151, -0.2970403403711027, 0.4192553372973262]
          orientation: [0, 0, 0.2060522485154384, 0.9785409909052006]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, 0.5417510376146736, 0.8405390016194516]
          position: [1.133085787705069, -0.3904346854044627, 0.4692553372973262]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.7241915826802258, 0.1336478909960371, 0.4692553372973262]
          orientation: [0, 0, 0.0169442815706545, 0.9998564353556236]
    - primitive_poses:
        - position: [0.6222782582916893, -0.2979055682943578, 0.4692553372973262]
          orientation: [0, 0, 0.4815028510787145, 0.8764445244298519]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [1.218812416347116, -0.02274286399059372, 0.4692553372973262]
          orientation: [0, 0, 0.01932339541329044, 0.9998132857637478]
      id: Object5
    - primitive_poses:
        - position: [1.821498121012616, 0.4194713485787329, -0.08074466270267383]
          orientation: [0, 0, -0.1738486986309247, 0.9847723747061216]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - position: [0.9759001870408143, 0.7276338610013532, -0.08074466270267383]
          orientation: [0, 0, -0.1738486986309247, 0.9847723747061216]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1738486986309247, 0.9847723747061216]
          position: [1.239413375325444, -1.177769193368002, -0.08074466270267383]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.3938154413536428, -0.869606680945382, -0.08074466270267383]
          orientation: [0, 0, -0.1738486986309247, 0.9847723747061216]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, -0.1738486986309247, 0.9847723747061216]
          position: [1.107656781183129, -0.2250676661833245, 0.2692553372973261]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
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