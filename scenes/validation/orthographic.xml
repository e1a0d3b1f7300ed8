<?xml version="1.0" encoding="utf-8"?>
<!-- An orthographic view from above and to the side, 5 x 3.33 scene units wide, the film's sampler and filter referenced by id. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="width" value="48"/>
    <default name="height" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sampler type="independent" id="samples"><integer name="sample_count" value="$spp"/></sampler>
    <rfilter type="box" id="pixel_box"/>
    <sensor type="orthographic">
        <transform name="to_world">
            <scale x="2.5" y="2.5"/>
            <lookat origin="2, 3, 4" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <ref id="samples"/>
        <film type="hdrfilm">
            <integer name="width" value="$width"/><integer name="height" value="$height"/>
            <ref id="pixel_box"/>
        </film>
    </sensor>
    <include filename="sensors-stage.xml"/>
</scene>
