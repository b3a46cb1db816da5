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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.2419752232216935, 0.9702824286499326]
          position: [0.7432146331183302, 0.4649939841524836, 0.2212379370047278]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - position: [0.5588440276302259, 0.7486312586730081, 0.2712379370047278]
          orientation: [0, 0, 0.1282754399553139, 0.9917385802237759]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - position: [1.235589483016261, 0.6804952414211549, 0.2712379370047278]
          orientation: [0, 0, 0.7844227779332277, 0.6202264952898404]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.9715631324630821, 0.4907477745396809, 0.3212379370047278]
          orientation: [0, 0, 0.2873868266122229, 0.9578146020445482]
      id: Object2
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.5026928617833735, 0.5766613306001558, 0.3212379370047278]
          orientation: [0, 0, -0.099316996756261, 0.9950558447420511]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6283536346472632, 0.2316543301828849, 0.3212379370047278]
          orientation: [0, 0, 0.1920228836596919, 0.9813904483695653]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, -0.1495162431260567, 0.9887592695097579]
          position: [0.7472689591921065, 0.7585435015565111, 0.3212379370047278]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [0.9005668710890951, 1.549143007299429, -0.2287620629952722]
          orientation: [0, 0, 0.2419752232216935, 0.9702824286499326]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.2419752232216935, 0.9702824286499326]
          position: [0.105960486664834, 1.126531254230251, -0.2287620629952722]
    - primitive_poses:
        - orientation: [0, 0, 0.2419752232216935, 0.9702824286499326]
          position: [1.69883351577532, 0.04821983672026897, -0.2287620629952722]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2419752232216935, 0.9702824286499326]
          position: [0.9042271313510587, -0.374391916348909, -0.2287620629952722]
    - primitive_poses:
        - orientation: [0, 0, 0.2419752232216935, 0.9702824286499326]
          position: [0.9023970012200768, 0.5873755454752597, 0.1212379370047277]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]