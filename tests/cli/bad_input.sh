# Bad scenes and options: exit 2, a message with file:line:col (or the option) and a
# suggestion, and nothing written under the output path.
source "$(dirname "$0")/lib.sh"

# a scene with a typo on line 3, column 3
printf '[scene]\n[[beanie]]\n  mas = 1.0\n' > typo.toml
for out in typo.mp4 typo.png typo_frames/; do
  name=typo-${out%/}
  run "$name" 2 "$AMBIENT" render typo.toml -o "$out"
  contains "$name" "$name.err" "typo.toml:3:3: unknown key 'mas' in [[beanie]] 1 (did you mean 'm'?)"
  absent "$name" "$out"
done
run typo-simulate 2 "$AMBIENT" simulate typo.toml --csv typo.csv
contains typo-simulate typo-simulate.err "typo.toml:3:3:"
absent typo-simulate typo.csv

# impossible values are located at their key
printf '[scene]\n[platform]\nM = 1\ndrive = "servo"\ntarget = 2\n[[beanie]]\nm = 1\n' > target.toml
run target 2 "$AMBIENT" render target.toml -o target.png
contains target target.err "target.toml:5:1: 'target' in [platform] must be between 1 and 1 (got 2)"
absent target target.png
printf '[scene]\n[[beanie]]\nm = 1\n[simulate]\nrtol = nan\n' > nan.toml
run nan 2 "$AMBIENT" simulate nan.toml --csv nan.csv
contains nan nan.err "nan.toml:5:1: 'rtol' in [simulate] must be finite"
absent nan nan.csv

# a TOML syntax error carries the parser's position
printf '[scene]\n[[beanie]]\nm = = 1\n' > syntax.toml
run syntax 2 "$AMBIENT" render syntax.toml -o syntax.png
contains syntax syntax.err "syntax.toml:3:"
absent syntax syntax.png

# bad --set options name the option
run set-index 2 "$AMBIENT" render "$SCENE" -o set.png --set beanie.3.m=1
contains set-index set-index.err "--set beanie.3.m=1: there is no [[beanie]] 3 (the scene has 1)"
run set-equals 2 "$AMBIENT" render "$SCENE" -o set.png --set platform.M2
contains set-equals set-equals.err "--set platform.M2: expected key=value"
run set-unknown 2 "$AMBIENT" render "$SCENE" -o set.png --set platform.omgea=2
contains set-unknown set-unknown.err "--set platform.omgea=2: unknown key 'omgea' in [platform] (did you mean 'omega'?)"
run set-value 2 "$AMBIENT" simulate "$SCENE" --csv set.csv --set beanie.1.m=-1
contains set-value set-value.err "--set beanie.1.m=-1: 'm' in [[beanie]] 1 must be > 0"
absent set set.png
absent set set.csv

# render options are validated like the scene keys they set
run crf 2 "$AMBIENT" render "$SCENE" -o crf.mp4 --crf 60
contains crf crf.err "--crf: Value 60 not in range 0 to 51"
run preset 2 "$AMBIENT" render "$SCENE" -o preset.mp4 --preset veryfst
contains preset preset.err "did you mean 'veryfast'?"
absent options crf.mp4
absent options preset.mp4

# outputs the CLI cannot write, and options that do not fit the output
run extension 2 "$AMBIENT" render "$SCENE" -o out.avi
contains extension extension.err "out.avi"
absent extension out.avi
run frames-still 2 "$AMBIENT" render "$SCENE" -o still.png --frames 0:3
run frames-range 2 "$AMBIENT" render "$SCENE" -o range/ --frames 5:3
run frames-syntax 2 "$AMBIENT" render "$SCENE" -o range/ --frames 3
run at-video 2 "$AMBIENT" render "$SCENE" -o at.mp4 --at 3
absent frames still.png
absent frames range
absent frames at.mp4

# missing inputs and missing required options
run missing-scene 2 "$AMBIENT" render nope.toml -o nope.png
contains missing-scene missing-scene.err "nope.toml"
run no-csv 2 "$AMBIENT" simulate "$SCENE"
run every 2 "$AMBIENT" simulate "$SCENE" --csv every.csv --every -1
absent every every.csv
no_temps all .
finish
