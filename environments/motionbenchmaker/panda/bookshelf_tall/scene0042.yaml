robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
          position: [1.208559137886316, 0.2414602921208248, 0.6799999999999999]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.9175896243190398, 0.600120791197516, 0.6799999999999999]
          orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
          position: [0.8240330898903702, 0.1295037096963134, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.265255247313963, 0.00329554398981341, 0.08000000000000007]
          orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
          position: [0.9881479950825491, 0.3037244992637487, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.837615176093206, 0.07244910449945863, 0.08000000000000007]
          orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.296287850420212, -0.1270638788570276, 0.3800000000000001]
          orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
    - primitive_poses:
        - orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
          position: [0.9848606971683127, 0.3175335328584585, 0.3800000000000001]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7145061672669035, 0.5895961605455501, 0.3800000000000001]
          orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.300558290336679, 0.2868083426151371, 0]
          orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
      id: shelf_bottom
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.300558290336679, 0.2868083426151371, 0.3]
          orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
    - primitive_poses:
        - orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
          position: [1.300558290336679, 0.2868083426151371, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
          position: [1.300558290336679, 0.2868083426151371, 0.9000000000000001]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.416349645844529, -0.1995992662785301, 0.12]
          orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
    - primitive_poses:
        - orientation: [0, 0, 0.1165864104702297, 0.9931805520113989]
          position: [1.184766934828829, 0.7732159515088043, 0.12]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]