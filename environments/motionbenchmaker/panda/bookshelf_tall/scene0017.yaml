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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7250354855884296, 1.024387825195457, 0.6799999999999999]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - primitive_poses:
        - position: [0.7232815345069797, 0.7603864018144008, 0.6799999999999999]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - id: Can3
      primitive_poses:
        - position: [0.4787885401047046, 0.7083751034628568, 0.6799999999999999]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7240343745823488, 1.025262120671142, 0.08000000000000007]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9975228970443982, 0.520884507363358, 0.08000000000000007]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3519893320568986, 0.8191120479607819, 0.08000000000000007]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9906526027695941, 0.7924177015973677, 0.3800000000000001]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5425363375912938, 0.9182357381570432, 0.3800000000000001]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6994503224444346, 0.5156656069291308, 0.3800000000000001]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9445828858260815, 0.9654181431760208, 0]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9445828858260815, 0.9654181431760208, 0.3]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9445828858260815, 0.9654181431760208, 0.6000000000000001]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9445828858260815, 0.9654181431760208, 0.9000000000000001]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.321183637105315, 0.6365232144587832, 0.12]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.5679821345468479, 1.294313071893258, 0.12]
          orientation: [0, 0, 0.4136484875866976, 0.9104366692512103]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world