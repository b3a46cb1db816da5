robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
          position: [1.205599568082758, -0.3595179540628936, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
          position: [0.9418926036480193, -0.552035939768704, 0.6799999999999999]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
          position: [0.7907287060086916, -0.3545037365058926, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
          position: [1.247947324010745, -0.2127496930545486, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9609821496277273, -0.4858756579430277, 0.08000000000000007]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8968128235782734, 0.0131611164503988, 0.08000000000000007]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.154229515804553, -0.5375555637440476, 0.3800000000000001]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.1006026745529, -0.001980792789216368, 0.3800000000000001]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7741322259322966, -0.4120235853454465, 0.3800000000000001]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.327084015821083, -0.2991958160792959, 0]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.327084015821083, -0.2991958160792959, 0.3]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.327084015821083, -0.2991958160792959, 0.6000000000000001]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.327084015821083, -0.2991958160792959, 0.9000000000000001]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.188471183693448, -0.77959823361022, 0.12]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.465696847948717, 0.1812066014516281, 0.12]
          orientation: [0, 0, -0.1399913656947314, 0.9901527243465646]