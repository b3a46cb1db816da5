robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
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
        - orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
          position: [1.122911172360375, -0.7313511796898544, 0.6799999999999999]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.029549624957146, -0.2172665192869846, 0.6799999999999999]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
          position: [0.7698628237469001, -0.4716334247092053, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
          position: [1.238901774392278, -0.1954544489635039, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
          position: [1.089851424298494, 0.06133826901350869, 0.08000000000000007]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7771581465016159, -0.4379277662734433, 0.08000000000000007]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.173401458339744, -0.4980772875314166, 0.3800000000000001]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.014201287248444, -0.2881785057418407, 0.3800000000000001]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8251209241698645, -0.2163314015791751, 0.3800000000000001]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
    - primitive_poses:
        - orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
          position: [1.309724887236734, -0.340954978432007, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.309724887236734, -0.340954978432007, 0.3]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.309724887236734, -0.340954978432007, 0.6000000000000001]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
          position: [1.309724887236734, -0.340954978432007, 0.9000000000000001]
    - primitive_poses:
        - position: [1.203953047819232, -0.8296392507246994, 0.12]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.415496726654235, 0.1477292938606853, 0.12]
          orientation: [0, 0, -0.1063754093167576, 0.9943260392309418]
name: ""