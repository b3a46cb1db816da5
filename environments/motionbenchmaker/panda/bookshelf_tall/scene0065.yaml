robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7374051503548891, 0.8885235104387126, 0.6799999999999999]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
      id: Can1
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
          position: [0.7302076979518273, 0.6250892474101021, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2096600143280582, 0.8270670903489601, 0.6799999999999999]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
          position: [0.4540936503704081, 1.145378565396095, 0.08000000000000007]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [0.300213034639838, 1.014929768823571, 0.08000000000000007]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6980831216122576, 0.3842543415872247, 0.08000000000000007]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
    - primitive_poses:
        - orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
          position: [0.9416605968708091, 0.7033420266547326, 0.3800000000000001]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8590135534909817, 0.5083116541773727, 0.3800000000000001]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.452371068855162, 0.6070210941478235, 0.3800000000000001]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
          position: [0.7947914317805571, 0.971475923775761, 0]
    - primitive_poses:
        - position: [0.7947914317805571, 0.971475923775761, 0.3]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
          position: [0.7947914317805571, 0.971475923775761, 0.6000000000000001]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
          position: [0.7947914317805571, 0.971475923775761, 0.9000000000000001]
    - primitive_poses:
        - position: [1.16521723353692, 0.6356415518107166, 0.12]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.4243656300241944, 1.307310295740805, 0.12]
          orientation: [0, 0, 0.405173577661421, 0.9142397781572646]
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