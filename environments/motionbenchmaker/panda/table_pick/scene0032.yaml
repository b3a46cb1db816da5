robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.6665261142159772, -0.5943271422597245, 0.334292301096759]
          orientation: [0, 0, -0.4152011640239969, 0.9097296265336852]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, -0.800590494525659, 0.5992118657663258]
          position: [0.8367645025022353, -0.3043336023192103, 0.3842923010967589]
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [0.9181816721643257, -0.9690819260726605, 0.3842923010967589]
          orientation: [0, 0, -0.3505611700733126, 0.9365398368659126]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.2825791006663702, 0.9592440001723157]
          position: [0.6267855540385121, -0.9020226416216983, 0.434292301096759]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.7782441176874212, 0.6279618565525519]
          position: [0.721718116324535, -0.4160059120212154, 0.434292301096759]
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2945414660294181, 0.9556386999223301]
          position: [0.3878770461240438, -0.5517481765262764, 0.434292301096759]
    - primitive_poses:
        - orientation: [0, 0, 0.08214003419709413, 0.9966207978875918]
          position: [1.063003961284307, -0.6406838061944582, 0.434292301096759]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitive_poses:
        - position: [1.732259003900569, -0.5401812404461598, -0.1157076989032411]
          orientation: [0, 0, -0.4152011640239969, 0.9097296265336851]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, -0.4152011640239969, 0.9097296265336851]
          position: [1.142564615792956, 0.1397161993448639, -0.1157076989032411]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4152011640239969, 0.9097296265336851]
          position: [0.4480082842953019, -1.654048417982761, -0.1157076989032411]
    - primitive_poses:
        - position: [-0.1416861038123107, -0.9741509781917375, -0.1157076989032411]
          orientation: [0, 0, -0.4152011640239969, 0.9097296265336851]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - position: [0.795286450044129, -0.7571661093189487, 0.2342923010967589]
          orientation: [0, 0, -0.4152011640239969, 0.9097296265336851]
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
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world