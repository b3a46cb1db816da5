robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
          position: [-0.1937862200522801, 1.115805134325322, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3979974726956035, 0.88416436604663, 0.6799999999999999]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
    - primitive_poses:
        - position: [0.03802448108128639, 0.7029596386137865, 0.6799999999999999]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
          position: [0.05025559435895081, 1.102872729308395, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitive_poses:
        - position: [0.3219812751023326, 0.8881926603678089, 0.08000000000000007]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.1548290101712722, 0.7131794423954608, 0.08000000000000007]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
          position: [0.07195058084805661, 1.101723056032974, 0.3800000000000001]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
          position: [0.3377723846254002, 0.8873558487561937, 0.3800000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4638871080016764, 0.6803920799099872, 0.3800000000000001]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
      id: Can9
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.06139478167514788, 1.202422747281082, 0]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.06139478167514788, 1.202422747281082, 0.3]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.06139478167514788, 1.202422747281082, 0.6000000000000001]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
      id: shelf_middle_top
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
          position: [0.06139478167514788, 1.202422747281082, 0.9000000000000001]
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
          position: [0.5606942035150074, 1.175963583454878, 0.12]
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.4379046401647118, 1.228881911107285, 0.12]
          orientation: [0, 0, 0.6881430346765098, 0.7255750573346659]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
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