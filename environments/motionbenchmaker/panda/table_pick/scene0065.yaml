world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6174135194665438, 0.7866387646054164]
          position: [0.3580986212029725, -0.8798069068014335, 0.2853235983660937]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [0.6891132800209379, -0.7000089778730185, 0.3353235983660937]
          orientation: [0, 0, -0.8640921385071786, 0.503333662862013]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.513273263194563, -1.395019861419732, 0.3353235983660937]
          orientation: [0, 0, -0.6259394305175432, 0.7798716749077208]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.7622776145391404, 0.6472502131112183]
          position: [0.1015365136529025, -1.009459771352566, 0.3853235983660937]
    - primitive_poses:
        - orientation: [-0, -0, -0.8904993130541934, 0.4549845859477104]
          position: [0.4041984064384849, -0.5564691199355545, 0.3853235983660937]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2537030604819389, 0.9672821496864799]
          position: [0.04728054376123558, -0.7270296885436239, 0.3853235983660937]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [0.5312961940101852, -0.9394576261715859, 0.3853235983660937]
          orientation: [0, 0, -0.8279733526866604, 0.5607674448831803]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.339384746898544, -1.261999113028992, -0.1646764016339063]
          orientation: [0, 0, -0.6174135194665439, 0.7866387646054164]
    - primitive_poses:
        - position: [1.125543764134659, -0.3877725782620728, -0.1646764016339063]
          orientation: [0, 0, -0.6174135194665439, 0.7866387646054164]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3119320409945268, -1.665920969360774, -0.1646764016339063]
          orientation: [0, 0, -0.6174135194665439, 0.7866387646054164]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - position: [-0.5257730237584113, -0.7916944345938545, -0.1646764016339063]
          orientation: [0, 0, -0.6174135194665439, 0.7866387646054164]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.6174135194665439, 0.7866387646054164]
          position: [0.4068058615700662, -1.026846773811424, 0.1853235983660936]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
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