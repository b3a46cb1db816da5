fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2037717551148838, -1.190302098834385, 0.6799999999999999]
          orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
          position: [0.6935195264073402, -0.6633226420453409, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
          position: [0.6807840467993284, -0.4377421738191056, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.9115770174200977, -0.7657470718241776, 0.08000000000000007]
          orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6544839092284785, -0.6867369459341771, 0.08000000000000007]
          orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
          position: [0.3191187846398299, -0.6546758606988855, 0.08000000000000007]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
          position: [0.2756800963908994, -1.147170111268668, 0.3800000000000001]
    - primitive_poses:
        - position: [0.1820980529592209, -0.9700829460959471, 0.3800000000000001]
          orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
          position: [-0.02548242586685057, -0.8613742056051245, 0.3800000000000001]
      id: Can9
    - primitive_poses:
        - position: [0.5877677349903664, -1.076583749016928, 0]
          orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
          position: [0.5877677349903664, -1.076583749016928, 0.3]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5877677349903664, -1.076583749016928, 0.6000000000000001]
          orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
      id: shelf_middle_top
    - primitive_poses:
        - position: [0.5877677349903664, -1.076583749016928, 0.9000000000000001]
          orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
          position: [0.1589870318233214, -1.33377455093561, 0.12]
      id: side_left
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.016548438157411, -0.8193929470982467, 0.12]
          orientation: [0, 0, -0.492756733166903, 0.8701671114899031]
      id: side_right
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
name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]