name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3665362752056573, 0.8012170617323362, 0.329606632201985]
          orientation: [0, 0, 0.469765402447035, 0.8827912928114861]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.9282297933430208, 0.3720073262052413]
          position: [0.01940757540139471, 0.8647539550118553, 0.3796066322019849]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.4122569614647879, 0.911067614243762]
          position: [0.7606785021279652, 1.224461032994024, 0.3796066322019849]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.8996554989227146, 0.4366004847204378]
          position: [0.7250117867161313, 0.7657117574530831, 0.429606632201985]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2589786654134587, 0.9658830420194071]
          position: [0.1214501532820693, 0.886357682661239, 0.429606632201985]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.405862792718677, 0.4730963224762806, 0.429606632201985]
          orientation: [0, 0, -0.2358306930705545, 0.9717941573223529]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.4556432449627427, 1.061195543834851, 0.429606632201985]
          orientation: [0, 0, 0.2932464223351157, 0.9560368903905616]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.08317744040923973, 1.827654526144816, -0.1203933677980151]
          orientation: [0, 0, 0.4697654024470351, 0.8827912928114862]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.4697654024470351, 0.8827912928114862]
          position: [-0.4195993995855555, 1.081185873645028, -0.1203933677980151]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.493173784019949, 0.8779649394879803, -0.1203933677980151]
          orientation: [0, 0, 0.4697654024470351, 0.8827912928114862]
    - primitive_poses:
        - position: [0.9903969440251534, 0.1314962869881929, -0.1203933677980151]
          orientation: [0, 0, 0.4697654024470351, 0.8827912928114862]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, 0.4697654024470351, 0.8827912928114862]
          position: [0.5367871922171965, 0.9795754065665043, 0.2296066322019849]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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