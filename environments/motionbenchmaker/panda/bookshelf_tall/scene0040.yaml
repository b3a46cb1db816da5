fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.07184471394063907, -1.340223695308264, 0.6799999999999999]
          orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4249567181243052, -0.9657161157194223, 0.6799999999999999]
          orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.6883555601441853, -0.6308135127031915, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.1335191386997503, -1.312996763509177, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.3647983315369025, -0.9922737738598231, 0.08000000000000007]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.3061370779752988, -0.7995485529894913, 0.08000000000000007]
          orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.1440458704634189, -1.308349608567463, 0.3800000000000001]
          orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.5564887475660609, -0.907649686904013, 0.3800000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.2658578814004466, -0.8173302987025476, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.5152135898430481, -1.253804038781432, 0]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5152135898430481, -1.253804038781432, 0.3]
          orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.5152135898430481, -1.253804038781432, 0.6000000000000001]
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.5152135898430481, -1.253804038781432, 0.9000000000000001]
    - primitive_poses:
        - position: [0.05780298023445161, -1.455733566630857, 0.12]
          orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, -0.5459583062382823, 0.8378123464412696]
          position: [0.9726241994516446, -1.051874510932005, 0.12]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
name: ""